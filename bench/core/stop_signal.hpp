#pragma once
// SIGINT/SIGTERM as a flag for as long as a command lasts: the frame loop and the launch loop poll
// it, finish what they are doing and leave every file whole. The handler can reach nothing but a
// global, so the flag is the one global texbench has; this class owns installing and restoring.
//
// A flag is only seen by code that polls it, and a process can wait where nothing polls: in
// open() on a FIFO, in a driver, in a library. So the first signal also arms a deadline
// (alarm(2): the kernel's timer, no thread of ours): a command that has not finished
// kStopDeadlineSeconds after the signal is ended there by SIGALRM's handler, with one line on
// stderr and exit 130, its files as they stood. They say so themselves: a run's meta.json still
// says "running" (every reader refuses it), a compile directory has no meta.json yet, an image
// or a JSON file is a temporary beside its name. The handler is installed without SA_RESTART,
// so a system call the signal interrupts returns EINTR to the code that made it, which then sees
// the flag, rather than going back to wait.
#include <csignal>

namespace texbench {

// How long a command may take to stop once a signal has asked it to: its frame, its files. The
// sanitizer build, which the tests run on, does everything several times slower (ab's ordinary
// stop, 0.3 s in the release build, is 1 s there): its deadline is scaled alike, so that its tests
// see the stop a user of the release build sees.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr unsigned kStopDeadlineSeconds = 3;
#else
inline constexpr unsigned kStopDeadlineSeconds = 1;
#endif
// How long a stopping command waits for the children it passed the signal on to before it
// kills them: half its own deadline, so that it still writes its own files in time (a child that
// is slower loses its partial output, which its parent marks as stopped, not as a result).
inline constexpr double kChildStopGraceSeconds = kStopDeadlineSeconds / 2.0;
// What a stopped command exits with (128 + SIGINT, as a shell reports Ctrl-C), SIGTERM too.
inline constexpr int kStoppedExitCode = 130;

class StopOnSignal {
 public:
  StopOnSignal();   // clears the flag and installs the handlers for SIGINT, SIGTERM and SIGALRM
  ~StopOnSignal();  // disarms the deadline and restores the dispositions it found
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  // Non-zero once a signal came: the signal's number.
  const volatile std::sig_atomic_t* flag() const;
  bool stopped() const { return *flag() != 0; }

 private:
  struct sigaction old_int_ {}, old_term_ {}, old_alarm_ {};
};

}  // namespace texbench
