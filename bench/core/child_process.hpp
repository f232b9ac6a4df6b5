#pragma once
// Runs a child process with a deadline: what `texbench run --isolate` and `--repetitions` stand
// on, so that a driver crash or hang costs one config and not the run.
#include <csignal>
#include <string>
#include <utility>
#include <vector>

#include "core/clock.hpp"
#include "core/stop_signal.hpp"

namespace texbench {

struct ChildOutcome {
  enum class Kind { exited, signalled, timed_out, stopped };
  Kind kind = Kind::exited;
  int code = 0;  // the exit status, or the signal that ended it
  double seconds = 0;
  bool ok() const { return kind == Kind::exited && code == 0; }
  // "exited with status 2", "killed by signal 11 (Segmentation fault)", "timed out after 30 s".
  std::string describe() const;
};

// Runs argv (argv[0] a path) with stdin from /dev/null and stdout and stderr into `log_path`,
// and waits at most `timeout_s` seconds, then kills it (SIGKILL) and reports timed_out. While it
// waits, a set `stop` flag (the parent's SIGINT/SIGTERM) is passed on as SIGTERM, the child given
// `grace_s` to finish its frame and write its files (then killed), and the outcome is `stopped`.
// The default grace lies inside the parent's own stop deadline (core/stop_signal.hpp).
// Throws std::runtime_error if the process cannot be started.
// `err_path`, when given, takes stderr apart from stdout (a child whose stdout is a document).
ChildOutcome runChild(const std::vector<std::string>& argv, const std::string& log_path, double timeout_s,
                      const volatile std::sig_atomic_t* stop, double grace_s = kChildStopGraceSeconds,
                      const std::string& err_path = "");

// A started child process (posix_spawn: stdin /dev/null, stdout and stderr into a log). Not
// copyable; whoever holds it reaps it (finished), or kills it.
class Child {
 public:
  // `fds`: parent descriptors the child gets as the given numbers (dup2), e.g. a pipe's end as 3.
  // `err_path`: stderr's own file; empty sends it to the log with stdout.
  Child(const std::vector<std::string>& argv, const std::string& log_path,
        const std::vector<std::pair<int, int>>& fds = {}, const std::string& err_path = "");
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();  // kills and reaps a child still running: nothing outlives its parent's scope

  // Whether it has exited (then `outcome` says how); never blocks.
  bool finished(ChildOutcome& outcome);
  // Waits up to `seconds` for it to exit; whether it did (then `outcome` says how).
  bool waitFor(double seconds, ChildOutcome& outcome);
  // SIGTERM, then SIGKILL after grace_s; reaped either way.
  void stop(double grace_s);
  // SIGTERM alone, never blocking: several children asked at once, then waited for together
  // (stopChildren), so that stopping N of them takes one grace, not N.
  void askToStop();
  void kill();  // SIGKILL, reaped
  double seconds() const;

 private:
  int pid_ = -1;
  Clock::time_point started_;
};

// Asks every child still running to stop (SIGTERM), waits at most `grace_s` for them together,
// then kills those still there; every one reaped.
void stopChildren(const std::vector<Child*>& children, double grace_s = kChildStopGraceSeconds);

// This executable's path (/proc/self/exe), for running texbench as its own child.
std::string selfExecutable();

// The last non-empty line of a text file ("" if none): a child's error message.
std::string lastLine(const std::string& path);

}  // namespace texbench
