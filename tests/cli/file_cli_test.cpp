// The executable's inputs and outputs (issue 11 §1, §4): a directory, FIFO or device as an
// input file is exit 2; two outputs naming one file, "-" for a binary output and an animation
// to "-" are exit 2 with nothing written; a file-size limit fails the run with the old file
// untouched and no temporary left; outputs through a symbolic link replace its target.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

class FileCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_files_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Slurp(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t Entries() {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(FileCli, DirectoriesFifosAndDevicesAreNoInputFiles) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  fs::create_directory(dir_ / "folder");
  for (const std::string input : {"folder", "fifo", "/dev/zero"}) {
    SCOPED_TRACE(input);
    for (const std::string command : {"spinup ", "hash ", "check "}) {
      const auto r = RunGyrophase(command + input, dir_.string());
      EXPECT_EQ(r.status, 2) << command << r.output;
      EXPECT_NE(r.output.find("allowed: a regular file"), std::string::npos) << r.output;
    }
  }
}

TEST_F(FileCli, OutputsThatCannotBeWrittenAsNamedAreRefused) {
  auto r = RunGyrophase("portrait -o x.png --json x.png", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("name the same file"), std::string::npos) << r.output;
  fs::create_symlink("a.csv", dir_ / "b.csv");
  r = RunGyrophase("simulate --t-end 1 --csv a.csv --json b.csv", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("name the same file"), std::string::npos) << r.output;
  r = RunGyrophase("hash a.png b.png --compare --diff -", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("standard output is not allowed"), std::string::npos) << r.output;
  r = RunGyrophase("animate -o - --duration 0.1", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("allowed: OUT.mp4"), std::string::npos) << r.output;
  EXPECT_EQ(Entries(), 1u);  // the link only: no file or directory named '-'
}

TEST_F(FileCli, AFileSizeLimitFailsTheRunAndKeepsTheOldFile) {
  std::ofstream(dir_ / "rows.csv") << "old";
  // ulimit -f counts 512- or 1024-byte blocks; the CSV of 1000 rows is far larger than 8 of them.
  const auto r = RunGyrophase("simulate --t-end 1 --csv rows.csv",
                              ".' && ulimit -f 8 && cd '" + dir_.string());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("cannot write 'rows.csv'"), std::string::npos) << r.output;
  EXPECT_EQ(Slurp("rows.csv"), "old");
  EXPECT_EQ(Entries(), 1u);
}

TEST_F(FileCli, OutputsGoThroughSymbolicLinks) {
  fs::create_directory(dir_ / "real");
  std::ofstream(dir_ / "real" / "rows.csv") << "old";
  fs::create_symlink("real/rows.csv", dir_ / "rows.csv");
  const auto r = RunGyrophase("simulate --t-end 1 --csv rows.csv", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ / "rows.csv"));
  EXPECT_EQ(Slurp("real/rows.csv").rfind("t,", 0), 0u);
  // real/, the link and the CSV's sidecar rows.csv.json (io/csv_sidecar.h) beside the link.
  EXPECT_TRUE(fs::is_regular_file(dir_ / "rows.csv.json"));
  EXPECT_EQ(Entries(), 3u);
}

}  // namespace
}  // namespace gyrophase
