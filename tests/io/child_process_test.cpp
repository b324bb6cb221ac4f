// Running another program (io/child_process.h): its exit status, its output (both streams, with
// a bound), a program that is not there, and arguments passed as they are, never through a
// shell.

#include "io/child_process.h"

#include <gtest/gtest.h>

namespace gyrophase {
namespace {

TEST(ChildProcess, ReportsTheExitStatusAndBothStreams) {
  const ProgramRun run = RunProgram({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_TRUE(run.started);
  EXPECT_EQ(run.exit_status, 3);
  EXPECT_NE(run.output.find("out\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("err\n"), std::string::npos) << run.output;
}

TEST(ChildProcess, ArgumentsAreNotInterpreted) {
  // Through a shell, "$HOME; false" would expand and fail; here printf sees it as written.
  const ProgramRun run = RunProgram({"printf", "%s", "$HOME; false"});
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.output, "$HOME; false");
}

TEST(ChildProcess, AMissingProgramIsNotStarted) {
  const ProgramRun run = RunProgram({"gyrophase-no-such-program"});
  EXPECT_FALSE(run.started);
  EXPECT_NE(run.output.find("gyrophase-no-such-program"), std::string::npos) << run.output;
}

TEST(ChildProcess, OutputIsBoundedAndTheProgramStillEnds) {
  // 1 MiB of output: the first kMaxCapturedOutput bytes are kept, the rest read and dropped,
  // so the program never blocks on a full pipe.
  const ProgramRun run = RunProgram({"head", "-c", "1048576", "/dev/zero"});
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.output.size(), kMaxCapturedOutput);
}

TEST(ChildProcess, AKilledProgramReportsItsSignal) {
  const ProgramRun run = RunProgram({"sh", "-c", "kill -TERM $$"});
  EXPECT_EQ(run.exit_status, 128 + 15);
}

TEST(ChildProcess, StandardInputIsEmpty) {
  const ProgramRun run = RunProgram({"wc", "-c"});
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.output, "0\n");  // /dev/null: no bytes, and no wait for a terminal
}

}  // namespace
}  // namespace gyrophase
