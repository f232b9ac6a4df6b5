#include "core/stop_signal.hpp"

#include <signal.h>
#include <unistd.h>

namespace texbench {
namespace {

volatile std::sig_atomic_t g_stop = 0;

// Both handlers run with SIGINT and SIGTERM blocked (sa_mask), so the first signal's test and
// set cannot interleave with a second's. Only async-signal-safe calls: alarm, write, _exit.
extern "C" void onStopSignal(int sig) {
  // The first signal starts the deadline; a second one does not move it (Ctrl-C twice, or a
  // terminal's SIGINT followed by a parent's SIGTERM to this child).
  if (g_stop == 0) ::alarm(kStopDeadlineSeconds);
  g_stop = sig;
}

template <std::size_t N>
void sayOnStderr(const char (&line)[N]) {
  if (::write(STDERR_FILENO, line, N - 1) < 0) {
    // Nothing left to tell it to: exit all the same.
  }
}

// The deadline as its line says it (a literal: the handler may not format).
#if defined(__SANITIZE_ADDRESS__)
#define TEXBENCH_STOP_DEADLINE_TEXT "3 s"
static_assert(kStopDeadlineSeconds == 3);
#else
#define TEXBENCH_STOP_DEADLINE_TEXT "1 s"
static_assert(kStopDeadlineSeconds == 1);
#endif
#define TEXBENCH_STOP_DEADLINE_LINE(SIGNAL)                                                                 \
  "texbench: stopped by " SIGNAL " and still busy " TEXBENCH_STOP_DEADLINE_TEXT " later (blocked in a system " \
  "call, a child or a driver): ended there; what it had written is marked unfinished\n"

extern "C" void onStopDeadline(int) {
  if (g_stop == 0) return;  // not our deadline: no signal asked for a stop
  if (g_stop == SIGTERM)
    sayOnStderr(TEXBENCH_STOP_DEADLINE_LINE("SIGTERM"));
  else
    sayOnStderr(TEXBENCH_STOP_DEADLINE_LINE("SIGINT"));
  ::_exit(kStoppedExitCode);
}
#undef TEXBENCH_STOP_DEADLINE_LINE
#undef TEXBENCH_STOP_DEADLINE_TEXT

void installHandler(int sig, void (*handler)(int), struct sigaction* old) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = 0;  // no SA_RESTART: an interrupted wait returns EINTR instead of resuming
  ::sigaction(sig, &sa, old);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop = 0;
  installHandler(SIGALRM, onStopDeadline, &old_alarm_);
  installHandler(SIGINT, onStopSignal, &old_int_);
  installHandler(SIGTERM, onStopSignal, &old_term_);
}

StopOnSignal::~StopOnSignal() {
  // The signals first, so that none arms the deadline again once it is disarmed.
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  ::alarm(0);
  ::sigaction(SIGALRM, &old_alarm_, nullptr);
}

const volatile std::sig_atomic_t* StopOnSignal::flag() const {
  return &g_stop;
}

}  // namespace texbench
