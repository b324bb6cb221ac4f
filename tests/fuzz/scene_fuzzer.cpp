// libFuzzer target (clang -fsanitize=fuzzer): a scene file's bytes through the parser, the
// domain checks and the computation of every command that takes a scene (scene_workload.h).
// A crash, a sanitizer report, an exit status 1 or a broken JSON promise aborts with the
// outcome of every command. At exit it prints the inputs' outcomes: how many scenes the
// parser refused and, per command, how many ended with status 0 and 2. Built by the `fuzz`
// preset; run by scripts/fuzz.sh.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/scene_workload.h"

namespace {

struct Tally {
  long inputs = 0, refused = 0;
  std::array<std::array<long, 3>, gyrophase::fuzz::kCommands.size()> status{};  // [command][0|2]
  ~Tally() {
    std::fprintf(stderr, "scene_fuzzer: %ld inputs, %ld refused by the parser (exit 2)\n", inputs,
                 refused);
    for (std::size_t c = 0; c < status.size(); ++c)
      std::fprintf(stderr, "scene_fuzzer:   %-8s exit 0: %ld, exit 2: %ld, exit 1: 0\n",
                   gyrophase::fuzz::kCommands[c], status[c][0], status[c][2]);
  }
};
Tally tally;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16384) return -1;  // a scene is a few hundred bytes; larger inputs add nothing
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const gyrophase::fuzz::WorkloadResult result = gyrophase::fuzz::RunSceneWorkload(text);
  if (result.AnyInternalError()) {
    std::fprintf(stderr, "scene_fuzzer: internal error on this scene:\n%.*s\n%s",
                 static_cast<int>(size), text.data(), result.Describe().c_str());
    std::abort();
  }
  ++tally.inputs;
  tally.refused += !result.parsed;
  for (std::size_t c = 0; c < result.commands.size(); ++c)
    ++tally.status[c][result.commands[c].status == 0 ? 0 : 2];
  return 0;
}
