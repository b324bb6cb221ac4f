#pragma once
// Checks of an algorithm's Options struct, run before the algorithm does anything (as Ceres
// validates its solver options): a violated constraint throws InputError naming the struct,
// the option, its value and what is allowed, e.g.
//   "OrbitOptions::max_steps = 0: allowed: at least 1".

#include <sstream>
#include <string>

#include "model/error.h"

namespace gyrophase {

template <typename T>
void RequireOption(bool ok, const char* options, const char* name, T value,
                   const std::string& allowed) {
  if (ok) return;
  std::ostringstream message;
  message << options << "::" << name << " = " << value << ": allowed: " << allowed;
  throw InputError(message.str());
}

}  // namespace gyrophase
