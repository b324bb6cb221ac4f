// Input files (issue 11 §1): only regular files within a size limit are read; a directory,
// FIFO or device is an InputError naming the file, never an empty read, a block or a
// bad_alloc. The readers of scenes and PNGs go through ReadInputFile.

#include "io/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/png.h"
#include "io/scene_file.h"
#include "model/error.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gyrophase_input_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string ErrorOf(const fs::path& path, std::uintmax_t limit = 1 << 20) {
    try {
      ReadInputFile(path, "the test file", limit);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(InputFileTest, OnlyRegularFilesWithinTheLimitAreRead) {
  std::ofstream(dir_ / "a.txt") << "hello";
  EXPECT_EQ(ReadInputFile(dir_ / "a.txt", "the test file", 5), "hello");
  EXPECT_NE(ErrorOf(dir_ / "a.txt", 4).find("over the limit"), std::string::npos);
  EXPECT_NE(ErrorOf(dir_).find("it is a directory"), std::string::npos);
  EXPECT_NE(ErrorOf("/dev/zero").find("it is a character device"), std::string::npos);
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_NE(ErrorOf(dir_ / "fifo").find("it is a FIFO"), std::string::npos);  // no block
  const std::string missing = ErrorOf(dir_ / "missing");
  EXPECT_EQ(missing.rfind((dir_ / "missing").string() + ": cannot read the test file", 0), 0u);
}

TEST_F(InputFileTest, ScenesAndPngsAreReadOnlyFromRegularFiles) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  for (const fs::path& p : {dir_, dir_ / "fifo", fs::path("/dev/zero")}) {
    SCOPED_TRACE(p);
    EXPECT_THROW(LoadScene(p.string()), SceneError);
    EXPECT_THROW(io::ReadPng(p.string()), InputError);
  }
}

}  // namespace
}  // namespace gyrophase
