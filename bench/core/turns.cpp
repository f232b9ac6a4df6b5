#include "core/turns.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace texbench {
namespace {

// A descriptor closed when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~Fd() { reset(); }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// A pipe whose ends are above the descriptors the children get (3, 4), so that mapping one end
// onto 3 or 4 never overwrites the other; close-on-exec, so no other child inherits them.
std::pair<Fd, Fd> makePipe() {
  int p[2];
  if (::pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const int r = ::fcntl(p[0], F_DUPFD_CLOEXEC, 10), w = ::fcntl(p[1], F_DUPFD_CLOEXEC, 10);
  ::close(p[0]);
  ::close(p[1]);
  if (r < 0 || w < 0) throw std::runtime_error(std::string("fcntl: ") + std::strerror(errno));
  return {Fd(r), Fd(w)};
}

// SIGPIPE ignored while turns are given: writing to a child that has exited is an EPIPE to
// handle, not the parent's death.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() : old_(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, old_); }

 private:
  void (*old_)(int);
};

// What a child writes when it gives the turn back: a turn done, or its unit's last turn.
constexpr char kTurnDone = 'd', kUnitDone = 'u';

struct Slot {
  std::unique_ptr<Child> child;
  Fd token;    // parent writes: "your turn"
  Fd release;  // parent reads: "done" (a byte) or the child's exit (end of file)
  double timeout_s = 0;
  std::vector<double> unit_timeouts_s;
  double unit_began_s = 0;  // when the children started the unit this one is in (its seconds)
  std::size_t units = 0;    // units it has ended
  bool waiting = false;     // it has ended a unit that another child has not
  bool done = false;
  ChildOutcome outcome;
  // Its seconds at which the first of its time limits, the launch's or the unit's, runs out.
  double limit() const {
    if (units >= unit_timeouts_s.size()) return timeout_s;
    return std::min(timeout_s, unit_began_s + unit_timeouts_s[units]);
  }
};

enum class TurnEnd { released, unit_ended, exited, timed_out, stopped };

// Gives slot `s` the turn; false when it has gone (EPIPE).
bool giveTurn(Slot& s) {
  const char t = 't';
  ssize_t put = 0;
  // A signal now returns EINTR (core/stop_signal.hpp: no SA_RESTART): write again, then see it.
  while ((put = ::write(s.token.get(), &t, 1)) < 0 && errno == EINTR) {
  }
  return put == 1;
}

// Waits until slot `s` gives its turn back, exits, runs past `limit` (its seconds), or a stop
// is asked.
TurnEnd awaitTurn(Slot& s, double limit, const volatile std::sig_atomic_t* stop) {
  for (;;) {
    if (stop && *stop) return TurnEnd::stopped;
    if (s.child->seconds() > limit) return TurnEnd::timed_out;
    pollfd p{s.release.get(), POLLIN, 0};
    const int n = ::poll(&p, 1, 20);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    if (n <= 0) continue;
    char b;
    const ssize_t got = ::read(s.release.get(), &b, 1);
    if (got == 1) return b == kUnitDone ? TurnEnd::unit_ended : TurnEnd::released;
    if (got == 0) return TurnEnd::exited;
    if (errno != EINTR) return TurnEnd::exited;
  }
}

// Every child still running has ended its unit: all start the next one now.
bool releaseBarrier(std::vector<Slot>& slots) {
  bool any = false;
  for (const Slot& s : slots) {
    if (s.done) continue;
    if (!s.waiting) return false;
    any = true;
  }
  for (Slot& s : slots) {
    s.waiting = false;
    if (!s.done) s.unit_began_s = s.child->seconds();
  }
  return any;
}

// The child has closed its end: wait for its exit status (briefly; it is on its way out).
void reapExited(Slot& s, double grace_s) {
  if (!s.child->waitFor(grace_s, s.outcome)) {
    s.outcome.kind = ChildOutcome::Kind::timed_out;
    s.outcome.seconds = s.child->seconds();
    s.child->kill();
  }
  s.done = true;
}

}  // namespace

void TurnClient::take() {
  char b;
  for (;;) {
    const ssize_t got = ::read(read_fd_, &b, 1);
    if (got == 1) return;
    if (got < 0 && errno == EINTR) continue;
    throw std::runtime_error("the parent run stopped giving turns");
  }
}

void TurnClient::give(bool unit_end) {
  const char b = unit_end ? kUnitDone : kTurnDone;
  while (::write(write_fd_, &b, 1) < 0) {
    if (errno != EINTR) throw std::runtime_error("the parent run stopped taking turns back");
  }
}

std::vector<ChildOutcome> runTakingTurns(const std::vector<TurnChild>& children, std::size_t first,
                                         const volatile std::sig_atomic_t* stop, double grace_s,
                                         const UnitEnded& unit_ended, TurnOrder order) {
  const IgnoreSigpipe sigpipe;
  std::vector<Slot> slots(children.size());
  for (std::size_t i = 0; i < children.size(); ++i) {
    auto [token_r, token_w] = makePipe();
    auto [release_r, release_w] = makePipe();
    slots[i].child = std::make_unique<Child>(
        children[i].argv, children[i].log_path,
        std::vector<std::pair<int, int>>{{token_r.get(), kTurnReadFd}, {release_w.get(), kTurnWriteFd}});
    slots[i].token = std::move(token_w);
    slots[i].release = std::move(release_r);
    slots[i].timeout_s = children[i].timeout_s;
    slots[i].unit_timeouts_s = children[i].unit_timeouts_s;
    // The child's ends close here, so the parent sees end of file when the child exits.
  }
  const std::size_t n = slots.size();
  bool stopped = false;
  std::size_t cycle = 0;
  // What a turn's end means for the slot (and, for a stop, for them all).
  const auto ended = [&](std::size_t i, TurnEnd how, double limit) {
    Slot& s = slots[i];
    switch (how) {
      case TurnEnd::released: break;
      case TurnEnd::unit_ended:
        s.waiting = true;
        ++s.units;
        if (unit_ended) unit_ended(i, s.units);
        break;
      case TurnEnd::exited: reapExited(s, grace_s); break;
      case TurnEnd::timed_out:
        s.child->kill();
        s.outcome.kind = ChildOutcome::Kind::timed_out;
        s.outcome.seconds = limit;
        s.done = true;
        break;
      case TurnEnd::stopped: stopped = true; break;
    }
  };
  while (!stopped) {
    bool any = false;
    if (order == TurnOrder::together) {
      // Every child its turn at once, then each awaited: a round ends when the last gives it back.
      std::vector<std::size_t> given;
      for (std::size_t i = 0; i < n; ++i) {
        Slot& s = slots[i];
        if (s.done || s.waiting) continue;
        any = true;
        if (giveTurn(s))
          given.push_back(i);
        else
          ended(i, TurnEnd::exited, 0);
      }
      for (std::size_t i : given) {
        if (stopped) break;
        const double limit = slots[i].limit();
        ended(i, awaitTurn(slots[i], limit, stop), limit);
      }
    } else {
      for (std::size_t k = 0; k < n && !stopped; ++k) {
        // 0 1, then 1 0, ...: each child is first in every other cycle.
        const std::size_t i = (first + (cycle % 2 == 0 ? k : n - 1 - k)) % n;
        Slot& s = slots[i];
        if (s.done || s.waiting) continue;
        any = true;
        const double limit = s.limit();
        ended(i, giveTurn(s) ? awaitTurn(s, limit, stop) : TurnEnd::exited, limit);
      }
    }
    ++cycle;
    if (releaseBarrier(slots)) {
      first = (first + 1) % n;  // the side that starts a unit alternates unit by unit
      cycle = 0;
    } else if (!any) {
      break;
    }
  }
  std::vector<ChildOutcome> out;
  std::vector<Child*> to_stop;
  for (Slot& s : slots) {
    if (stopped && !s.done) {
      s.token.reset();  // a child waiting for its turn sees the end of the pipe and gives up
      s.outcome.seconds = s.child->seconds();
      to_stop.push_back(s.child.get());
    }
    if (stopped) s.outcome.kind = ChildOutcome::Kind::stopped;
  }
  // All asked at once and given one grace together, inside this process's own stop deadline.
  stopChildren(to_stop);
  for (Slot& s : slots) out.push_back(s.outcome);
  return out;
}

}  // namespace texbench
