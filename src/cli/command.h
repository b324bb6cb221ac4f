#pragma once
// How a subcommand plugs into the gyrophase executable.
//
// Each subcommand lives in src/cli/<name>_command.cpp and defines one Register function that
// adds a CLI11 subcommand with its options and a callback. The callback does the work and
// reports problems by throwing:
//   gyrophase::InputError (or a CLI11 parse error)  -> message on stderr, exit status 2
//   any other std::exception                         -> "internal error: ..." , exit status 1
//   ExitStatus (the command has printed its result)  -> nothing more, its status (1: a mismatch
//                                                      of check or hash; 3: --strict and a
//                                                      validity warning, cli/validity_guard.h)
// Output files are written with io/atomic_output.h, so that a failure leaves no partial file.

#include <CLI/CLI.hpp>

namespace gyrophase::cli {

// Thrown by a command that has finished and printed everything, to end with a status other
// than 0 (e.g. 1: `check` found a mismatch, `hash --compare` different pixels; 3: --strict). main() returns
// the status and prints nothing; unlike std::exit, the stack is unwound.
class ExitStatus {
 public:
  explicit ExitStatus(int status) : status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

void RegisterSpinupCommand(CLI::App& app);
void RegisterPortraitCommand(CLI::App& app);
void RegisterOrbitCommand(CLI::App& app);
void RegisterDriftCommand(CLI::App& app);
void RegisterSimulateCommand(CLI::App& app);
void RegisterHashCommand(CLI::App& app);
void RegisterCheckCommand(CLI::App& app);
void RegisterAnimateCommand(CLI::App& app);
void RegisterValidateCommand(CLI::App& app);
void RegisterSweepCommand(CLI::App& app);
void RegisterSweepMergeCommand(CLI::App& app);

}  // namespace gyrophase::cli
