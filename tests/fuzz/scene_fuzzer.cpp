// libFuzzer target (clang -fsanitize=fuzzer): a scene file's bytes through the parser, the
// domain checks and the computation of every command that takes a scene (scene_workload.h).
// A crash, a sanitizer report, an exit status 1 or a broken JSON promise aborts with the
// outcome of every command. Built by the `fuzz` preset; run by scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/scene_workload.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16384) return -1;  // a scene is a few hundred bytes; larger inputs add nothing
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const gyrophase::fuzz::WorkloadResult result = gyrophase::fuzz::RunSceneWorkload(text);
  if (result.AnyInternalError()) {
    std::fprintf(stderr, "scene_fuzzer: internal error on this scene:\n%.*s\n%s",
                 static_cast<int>(size), text.data(), result.Describe().c_str());
    std::abort();
  }
  return 0;
}
