#pragma once
// A rendering environment for tests: the strings of Mesa's llvmpipe on these machines and a
// font file written by the test (so that the font hash is under the test's control).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "regress/environment_key.h"

namespace gyrophase::regress::testing {

inline EnvironmentInputs TestEnvironment(const std::filesystem::path& dir,
                                         const std::string& vector_width = "128",
                                         const std::string& font_bytes = "font v1") {
  std::filesystem::create_directories(dir);
  const std::filesystem::path font = dir / "TestSans.ttf";
  std::ofstream(font, std::ios::binary) << font_bytes;
  EnvironmentInputs in;
  in.gl_renderer = "llvmpipe (LLVM 15.0.6, " + vector_width + " bits)";
  in.gl_version = "4.5 (Core Profile) Mesa 22.3.6";
  in.vector_width = vector_width;
  in.freetype_version = "2.12.1";
  in.font_files = {font};
  in.rendering_version = 1;
  return in;
}

// Directories made by FreshDirectory; removed after the last test when every test passed, and
// kept for inspection otherwise.
class RemoveTestDirectories : public ::testing::Environment {
 public:
  static std::vector<std::filesystem::path>& List() {
    static std::vector<std::filesystem::path> directories;
    return directories;
  }
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    for (const auto& dir : List()) std::filesystem::remove_all(dir);
  }
};
inline const bool kRemoveTestDirectoriesRegistered =
    (::testing::AddGlobalTestEnvironment(new RemoveTestDirectories), true);

// A fresh, empty directory under the system temporary directory.
inline std::filesystem::path FreshDirectory(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("gyrophase-regress-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RemoveTestDirectories::List().push_back(dir);
  return dir;
}

// The bytes of a file ("" when it cannot be read).
inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gyrophase::regress::testing
