// runChild: exit codes, signals, the deadline and the stop flag, with /bin/sh as the child.
#include <gtest/gtest.h>

#include <csignal>

#include "core/child_process.hpp"
#include "support/scratch_dir.hpp"

namespace texbench {
namespace {

using ChildProcess = testing::ScratchDir;

TEST_F(ChildProcess, ExitStatusAndOutput) {
  const ChildOutcome ok = runChild({"/bin/sh", "-c", "echo one; echo two >&2"}, path("log"), 30, nullptr);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(lastLine(path("log")), "two");
  const ChildOutcome bad = runChild({"/bin/sh", "-c", "echo 'texbench: bad'; exit 2"}, path("log"), 30, nullptr);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.kind, ChildOutcome::Kind::exited);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.describe(), "exited with status 2");
  EXPECT_EQ(lastLine(path("log")), "texbench: bad");
}

TEST_F(ChildProcess, ACrashIsNamedByItsSignal) {
  const ChildOutcome o = runChild({"/bin/sh", "-c", "kill -SEGV $$"}, path("log"), 30, nullptr);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::signalled);
  EXPECT_EQ(o.code, SIGSEGV);
  EXPECT_NE(o.describe().find("signal 11"), std::string::npos) << o.describe();
}

TEST_F(ChildProcess, AHangIsKilledAtTheDeadline) {
  const ChildOutcome o = runChild({"/bin/sh", "-c", "sleep 30"}, path("log"), 0.3, nullptr);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::timed_out);
  EXPECT_NE(o.describe().find("timed out"), std::string::npos);
}

TEST_F(ChildProcess, TheStopFlagIsPassedOnAsSigterm) {
  volatile std::sig_atomic_t stop = 1;
  const ChildOutcome o =
      runChild({"/bin/sh", "-c", "trap 'echo got-term; exit 0' TERM; sleep 30 & wait"}, path("log"), 30, &stop, 5);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::stopped);
  EXPECT_LT(o.seconds, 20);
}

TEST_F(ChildProcess, AMissingProgramThrows) {
  // posix_spawn in glibc reports a failed exec as an error of the spawn itself.
  EXPECT_ANY_THROW(runChild({path("no-such-program")}, path("log"), 5, nullptr));
}

}  // namespace
}  // namespace texbench
