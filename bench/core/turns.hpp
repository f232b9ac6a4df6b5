#pragma once
// Processes that take turns: `texbench ab` runs the base and the current child at the same time
// and lets one work while the other waits, a block of frames each, so that both sides see the
// machine as it is within a fraction of a second (a shared machine here changes speed by 40%
// within seconds: launches even back to back do not see the same machine). A token goes to one
// child through a pipe; the child works its turn and hands it back through another; the parent
// passes it on. Only one process ever works, so neither disturbs the other's frames.
#include <csignal>
#include <string>
#include <vector>

#include "core/child_process.hpp"

namespace texbench {

// The child's end. Each turn: take() blocks until the parent gives the turn, give() hands it
// back. take() throws when the parent has gone (the pipe closed).
class TurnClient {
 public:
  TurnClient(int read_fd, int write_fd) : read_fd_(read_fd), write_fd_(write_fd) {}
  void take();
  void give();

 private:
  int read_fd_, write_fd_;
};

// The descriptors a child finds its turn pipes at (passed on its command line as --worker-turns).
constexpr int kTurnReadFd = 3, kTurnWriteFd = 4;

struct TurnChild {
  std::vector<std::string> argv;
  std::string log_path;
  double timeout_s = 120;
};

// Starts every child at once and gives the turn round-robin, reversing the order every cycle
// (0 1 1 0 0 1 ...: ABBA) and starting with child `first`, until every child has exited. A child
// that exits leaves the rotation; one past its timeout is killed (timed_out). The stop flag is
// passed on as SIGTERM (grace_s to write its files), and every outcome is then `stopped`.
std::vector<ChildOutcome> runTakingTurns(const std::vector<TurnChild>& children, std::size_t first,
                                         const volatile std::sig_atomic_t* stop, double grace_s = 10);

}  // namespace texbench
