#include "cli/verbosity.h"

#include <sys/resource.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <streambuf>

namespace gyrophase::cli {
namespace {

Verbosity& Level() {
  static Verbosity level = Verbosity::kNormal;
  return level;
}

// A stream buffer that discards everything.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

NullBuffer& Null() {
  static NullBuffer buffer;
  return buffer;
}

const std::chrono::steady_clock::time_point kStart = std::chrono::steady_clock::now();

}  // namespace

Verbosity CurrentVerbosity() { return Level(); }

void AddVerbosityFlags(CLI::App& command) {
  auto quiet = std::make_shared<bool>(false), verbose = std::make_shared<bool>(false);
  CLI::Option* q = command.add_flag(
      "-q,--quiet", *quiet,
      "Errors only: no report and no warnings (the outputs asked for are still written)");
  command
      .add_flag("--verbose", *verbose,
                "After the command, its wall time, CPU time and peak memory on standard error")
      ->excludes(q);
  command.parse_complete_callback([quiet, verbose] {
    if (*quiet) {
      Level() = Verbosity::kQuiet;
      std::cout.rdbuf(&Null());
    } else if (*verbose) {
      Level() = Verbosity::kVerbose;
    }
  });
}

std::ostream& Warnings() {
  static std::ostream nowhere(&Null());
  return Level() == Verbosity::kQuiet ? nowhere : std::cerr;
}

void ReportResources(const std::string& command) {
  if (Level() != Verbosity::kVerbose) return;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - kStart).count();
  const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  std::cerr << "gyrophase: verbose: " << command << ": wall " << wall << " s, CPU " << cpu
            << " s, peak memory " << static_cast<double>(usage.ru_maxrss) / 1024.0 << " MiB\n";
}

}  // namespace gyrophase::cli
