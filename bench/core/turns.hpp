#pragma once
// Processes that take turns: `texbench ab` runs the base and the current child at the same time
// and lets one work while the other waits, a block of frames each, so that both sides see the
// machine as it is within a fraction of a second (a shared machine here changes speed by 40%
// within seconds: launches even back to back do not see the same machine). A token goes to one
// child through a pipe; the child works its turn and hands it back through another; the parent
// passes it on. Only one process ever works, so neither disturbs the other's frames.
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "core/child_process.hpp"

namespace texbench {

// The child's end. Each turn: take() blocks until the parent gives the turn, give() hands it
// back. take() throws when the parent has gone (the pipe closed). A child that measures several
// units (paired groups or lone configs) in one launch ends each with give(unit_end): the parent
// then holds it until every other child has ended that unit too, so that both sides start every
// unit together and their turns line up unit by unit however long each side sampled the last.
class TurnClient {
 public:
  TurnClient(int read_fd, int write_fd) : read_fd_(read_fd), write_fd_(write_fd) {}
  void take();
  void give(bool unit_end = false);

 private:
  int read_fd_, write_fd_;
};

// The descriptors a child finds its turn pipes at (passed on its command line as --worker-turns).
constexpr int kTurnReadFd = 3, kTurnWriteFd = 4;

struct TurnChild {
  std::vector<std::string> argv;
  std::string log_path;
  double timeout_s = 120;  // the whole launch
  // Unit k may take unit_timeouts_s[k] from the moment the children start it together (the first
  // from the start, so a context that never comes up is caught too); units past the list have only
  // timeout_s. The other children's turns count: each child waits for them.
  std::vector<double> unit_timeouts_s;
};

// Called when child `child` has ended its `units_done`-th unit (progress).
using UnitEnded = std::function<void(std::size_t child, std::size_t units_done)>;

// How the turns go round. abba: one child works at a time, as below. together (texbench ab
// --duet, each child pinned to a CPU of its own): every child is given its turn at the same
// moment and the next turn starts once all have given theirs back, so that turn k of each child
// was worked at the same time as turn k of the others, on the same machine moment (Bulej et
// al., "Duet benchmarking", ICPE 2020); units end together as with abba.
enum class TurnOrder { abba, together };

// Starts every child at once and gives the turn round-robin, reversing the order every cycle
// (0 1 1 0 0 1 ...: ABBA) and starting with child `first`, until every child has exited. A child
// that exits leaves the rotation; one past its timeout is killed (timed_out). A child that ends a
// unit waits out of the rotation until every child still running has ended it; then all start
// the next one, the first child alternating by unit (first, first + 1, ...). The stop flag is
// passed on as SIGTERM to every child at once, which have kChildStopGraceSeconds together to
// write their files before they are killed (core/stop_signal.hpp), and every outcome is then
// `stopped`. `grace_s`: how long a child that has closed its end of the pipe has to exit.
std::vector<ChildOutcome> runTakingTurns(const std::vector<TurnChild>& children, std::size_t first,
                                         const volatile std::sig_atomic_t* stop, double grace_s = 10,
                                         const UnitEnded& unit_ended = {}, TurnOrder order = TurnOrder::abba);

}  // namespace texbench
