#pragma once
// Runs the gyrophase executable for end-to-end tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace gyrophase::testing {

struct RunResult {
  int status = -1;     // exit status
  std::string output;  // stdout and stderr together
};

// Runs `gyrophase ARGS` through the shell (ARGS is shell text) in directory `cwd`.
inline RunResult RunGyrophase(const std::string& args, const std::string& cwd = ".") {
  const std::string command = "cd '" + cwd + "' && '" GYROPHASE_BINARY "' " + args + " 2>&1";
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace gyrophase::testing
