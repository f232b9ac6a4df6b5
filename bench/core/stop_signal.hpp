#pragma once
// SIGINT/SIGTERM as a flag for as long as a run lasts: the frame loop and the launch loop poll
// it, finish what they are doing and leave every file whole. The handler can reach nothing but a
// global, so the flag is the one global texbench has; this class owns installing and restoring.
#include <csignal>

namespace texbench {

class StopOnSignal {
 public:
  StopOnSignal();   // clears the flag and installs the handler for SIGINT and SIGTERM
  ~StopOnSignal();  // restores the default disposition
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const volatile std::sig_atomic_t* flag() const;
  bool stopped() const { return *flag() != 0; }
};

}  // namespace texbench
