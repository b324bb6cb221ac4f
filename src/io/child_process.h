#pragma once
// Running another program and collecting what it says: for the tools gyrophase hands a file to
// (poppler's pdftoppm rasterises the golden set's PDF cases, regress/pdf_raster.h).
//
//   const ProgramRun run = RunProgram({"pdftoppm", "-v"});
//   if (!run.started) ...;           // not on PATH (or not executable)
//   if (run.exit_status != 0) ...;   // run.output says why
//
// The program is looked up on PATH (posix_spawnp) and run directly, never through a shell, so
// no argument is ever interpreted. Its standard input is /dev/null; its standard output and
// error are captured together, the first kMaxCapturedOutput bytes kept (the rest is read and
// dropped, so a talkative program never blocks). RunProgram waits for it to end.

#include <cstddef>
#include <string>
#include <vector>

namespace gyrophase {

inline constexpr std::size_t kMaxCapturedOutput = 64 * 1024;

struct ProgramRun {
  bool started = false;  // false: posix_spawnp failed (output names the error)
  int exit_status = -1;  // the exit status; 128 + N when killed by signal N
  std::string output;    // standard output and error, interleaved as written
};

// `argv` is the command line, argv[0] the program's name; it must not be empty.
ProgramRun RunProgram(const std::vector<std::string>& argv);

}  // namespace gyrophase
