#pragma once
// How much a command says, on every command: -q/--quiet (errors only: no report on standard
// output, no warnings or notes on standard error; the outputs asked for — files, and '-' for
// standard output — are written as always) and --verbose (after the command, its wall time,
// CPU time and peak memory on standard error). Registered on each subcommand by main().

#include <CLI/CLI.hpp>
#include <ostream>

namespace gyrophase::cli {

enum class Verbosity { kQuiet, kNormal, kVerbose };
Verbosity CurrentVerbosity();

// Adds -q/--quiet and --verbose to `command`; when it has been parsed they take effect (the
// report stream std::cout is silenced for --quiet).
void AddVerbosityFlags(CLI::App& command);

// Where warnings and notes go: std::cerr, or nowhere with --quiet.
std::ostream& Warnings();

// With --verbose: "gyrophase: verbose: COMMAND: wall W s, CPU C s, peak memory M MiB" on
// standard error (from the process start).
void ReportResources(const std::string& command);

}  // namespace gyrophase::cli
