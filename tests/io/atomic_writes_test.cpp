// Whole or not at all, for every writer (issue 11 §4): a file-size limit fails the write with
// the old target untouched and no temporary left; symbolic links are written through, devices
// and FIFOs written directly, "-" is no file name; two outputs naming one file are refused;
// SIGINT/SIGTERM remove live temporaries; stale temporaries of dead processes are swept.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "io/atomic_output.h"
#include "io/frame_output.h"
#include "io/temporary_files.h"
#include "model/error.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t Entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// Runs `body` in a child process; returns its raw wait status.
template <typename F>
int InChild(F body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

class AtomicWritesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gyrophase_writes_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicWritesTest, AFileSizeLimitLeavesTheOldTargetUntouched) {
  const fs::path target = dir_ / "out.bin";
  std::ofstream(target) << "old";
  const int status = InChild([&] {
    std::signal(SIGXFSZ, SIG_IGN);  // so that write() fails with EFBIG
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteFileAtomically(target.string(), std::string(100000, 'x'));
    } catch (const InputError& e) {
      ::_exit(std::string(e.what()).find("File too large") != std::string::npos ? 3 : 4);
    }
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(Slurp(target), "old");
  EXPECT_EQ(Entries(dir_), 1u);  // no temporary left
}

// Frames of noise, which no encoder compresses below a few kB.
figure::Image Noise(int size, unsigned seed) {
  std::mt19937 random(seed);
  figure::Image image{size, size, std::vector<std::uint8_t>(4u * size * size)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(random());
  return image;
}

TEST_F(AtomicWritesTest, VideoAndFrameWritersFailWholeUnderAFileSizeLimit) {
  for (const std::string target : {"anim.gif", "anim.mp4", "frames"}) {
    SCOPED_TRACE(target);
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "frames");
    std::ofstream(dir_ / "anim.gif") << "old";
    std::ofstream(dir_ / "anim.mp4") << "old";
    std::ofstream(dir_ / "frames" / "frame_00000.png") << "old";
    const int status = InChild([&] {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{8192, 8192};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      try {
        FrameOutput out((dir_ / target).string(), 64, 64, 10, {});
        for (unsigned k = 0; k < 20; ++k) out.Add(Noise(64, k));
        out.Finish();
      } catch (const InputError& e) {  // EFBIG from write() or FFmpeg's I/O: exit 2, not 1
        const std::string what = e.what();
        const bool names_target = what.find(target) != std::string::npos;
        ::_exit(what.find("too large") != std::string::npos && names_target ? 3 : 4);
      } catch (const std::exception&) {
        ::_exit(5);  // an internal error: the CLI's exit 1
      }
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);
    EXPECT_EQ(Slurp(dir_ / "anim.gif"), "old");
    EXPECT_EQ(Slurp(dir_ / "anim.mp4"), "old");
    EXPECT_EQ(Slurp(dir_ / "frames" / "frame_00000.png"), "old");
    EXPECT_EQ(Entries(dir_), 3u);  // no temporary left
    EXPECT_EQ(Entries(dir_ / "frames"), 1u);
  }
}

TEST_F(AtomicWritesTest, WritesGoThroughToWhatTheUserNamed) {
  // A symbolic link (a chain of them, relative): the real target is replaced, the links stay.
  std::ofstream(dir_ / "real.txt") << "old";
  fs::create_symlink("real.txt", dir_ / "link1");
  fs::create_symlink(dir_ / "link1", dir_ / "link2");
  WriteFileAtomically((dir_ / "link2").string(), "new");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link2"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link1"));
  EXPECT_EQ(Slurp(dir_ / "real.txt"), "new");
  EXPECT_EQ(Entries(dir_), 3u);
  // A dangling link: its target is created.
  fs::create_symlink("later.txt", dir_ / "dangling");
  WriteFileAtomically((dir_ / "dangling").string(), "made");
  EXPECT_EQ(Slurp(dir_ / "later.txt"), "made");
  // A folder of PNG frames through a link: the frames replace the real folder's.
  fs::create_directory(dir_ / "real_frames");
  fs::create_directory_symlink("real_frames", dir_ / "frames");
  FrameOutput frames((dir_ / "frames/").string(), 8, 8, 10, {});
  frames.Add(Noise(8, 1));
  frames.Finish();
  EXPECT_TRUE(fs::is_symlink(dir_ / "frames"));
  EXPECT_TRUE(fs::exists(dir_ / "real_frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "real_frames" / "frames.txt"));
  // A character device is written in place (never renamed over, even as root). The test makes
  // its own null device in its folder (mknod needs root; elsewhere the real /dev/null is only
  // stat'ed, never written: a regression must not replace the machine's /dev/null).
  const fs::path device = dir_ / "null";
  const bool own_device = ::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
  const std::string null_device = own_device ? device.string() : "/dev/null";
  EXPECT_EQ(AtomicFile(null_device).TemporaryPath(), null_device);
  if (own_device) WriteFileAtomically(null_device, "discarded");
  struct stat st {};
  ASSERT_EQ(::stat(null_device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A FIFO is written directly to its reader.
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = Slurp(fifo); });
  WriteFileAtomically(fifo.string(), "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
  // "-" is standard output for text only: no file named "-".
  EXPECT_THROW(AtomicFile("-"), InputError);
  EXPECT_FALSE(fs::exists("-"));
}

TEST_F(AtomicWritesTest, TwoOutputsNamingOneFileAreRefused) {
  const std::string a = (dir_ / "x.png").string();
  fs::create_symlink(a, dir_ / "alias.png");
  EXPECT_THROW(RequireDistinctOutputs({{"-o", a}, {"--json", a}}), InputError);
  EXPECT_THROW(RequireDistinctOutputs({{"-o", a}, {"--json", (dir_ / "alias.png").string()}}),
               InputError);
  EXPECT_THROW(RequireDistinctOutputs({{"-o", a}, {"--json", (dir_ / "." / "x.png").string()}}),
               InputError);
  EXPECT_NO_THROW(RequireDistinctOutputs({{"-o", a}, {"--json", (dir_ / "x.json").string()}}));
  EXPECT_NO_THROW(RequireDistinctOutputs({{"-o", a}, {"--json", std::nullopt}}));
  EXPECT_NO_THROW(RequireDistinctOutputs({{"--csv", "-"}, {"--json", "-"}}));
}

TEST_F(AtomicWritesTest, InterruptedWritersRemoveTheirTemporaries) {
  for (int signal : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal);
    const int status = InChild([&] {
      AtomicFile file((dir_ / "out.txt").string());
      file.Write("partial");
      const fs::path frames = dir_ / TemporaryName("frames");
      fs::create_directory(frames);
      const LiveTemporary live(frames, true);
      std::ofstream(frames / "frame_00000.png") << "frame";
      std::ofstream(frames / "frames.txt") << "list";
      ::raise(signal);
      ::_exit(5);  // not reached: the handler re-raises with the default action
    });
    EXPECT_TRUE(WIFSIGNALED(status));
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), signal);
    }
    EXPECT_EQ(Entries(dir_), 0u);
  }
}

TEST_F(AtomicWritesTest, StaleTemporariesOfDeadProcessesAreSwept) {
  const int dead = [] {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return static_cast<int>(pid);
  }();
  const std::string stale = ".out.txt.tmp-" + std::to_string(dead);
  const std::string live = ".out.txt.tmp-" + std::to_string(::getppid());
  const std::string other = ".other.txt.tmp-" + std::to_string(dead);
  std::ofstream(dir_ / stale) << "stale";
  std::ofstream(dir_ / live) << "another run's";
  std::ofstream(dir_ / other) << "another target's";
  fs::create_directory(dir_ / (".frames.tmp-" + std::to_string(dead)));
  std::ofstream(dir_ / (".frames.tmp-" + std::to_string(dead)) / "frame_00000.png") << "x";
  WriteFileAtomically((dir_ / "out.txt").string(), "new");
  EXPECT_FALSE(fs::exists(dir_ / stale));
  EXPECT_TRUE(fs::exists(dir_ / live));
  EXPECT_TRUE(fs::exists(dir_ / other));
  SweepStaleTemporaries(dir_, "frames");
  EXPECT_FALSE(fs::exists(dir_ / (".frames.tmp-" + std::to_string(dead))));
  EXPECT_EQ(Slurp(dir_ / "out.txt"), "new");
}

}  // namespace
}  // namespace gyrophase
