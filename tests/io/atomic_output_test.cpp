#include "io/atomic_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/error.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;

class AtomicOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gyrophase_atomic_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicOutputTest, UncommittedOutputLeavesNothingBehind) {
  const fs::path target = dir_ / "out.txt";
  {
    AtomicFile f(target.string());
    std::ofstream(f.TemporaryPath()) << "partial";
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicOutputTest, CommitReplacesTheTarget) {
  const fs::path target = dir_ / "out.txt";
  std::ofstream(target) << "old";
  WriteTextOutput(target.string(), "new");
  std::ifstream in(target);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicOutputTest, MissingDirectoryIsAnInputError) {
  EXPECT_THROW(AtomicFile((dir_ / "no" / "out.txt").string()), InputError);
  EXPECT_THROW(AtomicFile(dir_.string()), InputError);  // a directory is not a file
}

}  // namespace
}  // namespace gyrophase
