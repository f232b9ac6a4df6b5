#include "core/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/clock.hpp"

extern char** environ;

namespace texbench {
namespace {

// Polls rather than blocking in waitpid so the deadline and the stop flag are seen; 10 ms is
// nothing beside a child that builds a scene and measures for seconds.
bool reap(pid_t pid, int& status) {
  const pid_t r = ::waitpid(pid, &status, WNOHANG);
  if (r == pid) return true;
  if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  return false;
}

ChildOutcome outcomeOf(int status) {
  ChildOutcome o;
  if (WIFSIGNALED(status)) {
    o.kind = ChildOutcome::Kind::signalled;
    o.code = WTERMSIG(status);
  } else {
    o.code = WEXITSTATUS(status);
  }
  return o;
}

}  // namespace

std::string ChildOutcome::describe() const {
  switch (kind) {
    case Kind::exited:
      return "exited with status " + std::to_string(code);
    case Kind::signalled:
      return "killed by signal " + std::to_string(code) + " (" + ::strsignal(code) + ")";
    case Kind::timed_out: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "timed out after %g s (killed)", seconds);
      return buf;
    }
    case Kind::stopped:
      return "stopped by a signal to texbench";
  }
  return "";
}

Child::Child(const std::vector<std::string>& argv, const std::string& log_path,
             const std::vector<std::pair<int, int>>& fds, const std::string& err_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err_path.empty())
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  else
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  for (const auto& [from, to] : fds) posix_spawn_file_actions_adddup2(&actions, from, to);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  pid_ = pid;
  started_ = Clock::now();
}

Child::~Child() {
  if (pid_ > 0) kill();
}

double Child::seconds() const {
  return secondsSince(started_);
}

bool Child::finished(ChildOutcome& outcome) {
  if (pid_ <= 0) return true;
  int status = 0;
  if (!reap(pid_, status)) return false;
  pid_ = -1;
  outcome = outcomeOf(status);
  outcome.seconds = seconds();
  return true;
}

void Child::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

bool Child::waitFor(double wait_s, ChildOutcome& outcome) {
  const double asked = seconds();
  while (!finished(outcome)) {
    if (seconds() - asked > wait_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void Child::askToStop() {
  if (pid_ > 0) ::kill(pid_, SIGTERM);
}

void Child::stop(double grace_s) {
  stopChildren({this}, grace_s);
}

void stopChildren(const std::vector<Child*>& children, double grace_s) {
  for (Child* c : children) c->askToStop();
  const Clock::time_point asked = Clock::now();
  for (Child* c : children) {
    ChildOutcome ignored;
    if (!c->waitFor(std::max(0.0, grace_s - secondsSince(asked)), ignored)) c->kill();
  }
}

ChildOutcome runChild(const std::vector<std::string>& argv, const std::string& log_path, double timeout_s,
                      const volatile std::sig_atomic_t* stop, double grace_s, const std::string& err_path) {
  Child child(argv, log_path, {}, err_path);
  ChildOutcome o;
  while (!child.finished(o)) {
    if (stop && *stop) {
      o.seconds = child.seconds();
      child.stop(grace_s);
      o.kind = ChildOutcome::Kind::stopped;
      return o;
    }
    if (child.seconds() > timeout_s) {
      child.kill();
      o.kind = ChildOutcome::Kind::timed_out;
      o.seconds = timeout_s;
      return o;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return o;
}

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find texbench's own path: " + ec.message());
  return p.string();
}

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace texbench
