#pragma once
// Error types shared by every module.
//
// InputError: the user gave something the model cannot accept (a bad value, an option out of
// range, a physically meaningful degeneracy such as "no stable stationary speed"), or the
// machine lacks what a command needs (a render backend's library: render/context.h
// BackendUnavailable, naming the Debian package). The CLI reports it and exits with status 2.
// Any other std::exception is an internal failure (a solver that did not converge, a GL
// error): exit status 1.

#include <stdexcept>
#include <string>

namespace gyrophase {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gyrophase
