#include "run_command.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace texbench::testing {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

// Starts `exe` (TEXBENCH_BINARY unless given) with stdout and stderr on the given descriptors.
pid_t start(const std::vector<std::string>& args, int out_fd, int err_fd,
            const std::map<std::string, std::string>& env, const char* exe = TEXBENCH_BINARY) {
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(exe)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for it, killing it after the timeout, so a hang fails a test instead of stalling it.
int waitStatus(pid_t pid, int timeout_s) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status;
}

}  // namespace

CommandResult runTexbench(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                          int timeout_s) {
  return runBinary(TEXBENCH_BINARY, args, env, timeout_s);
}

CommandResult runBinary(const std::string& exe, const std::vector<std::string>& args,
                        const std::map<std::string, std::string>& env, int timeout_s) {
  char out_path[] = "/tmp/texbench-cli-out-XXXXXX";
  char err_path[] = "/tmp/texbench-cli-err-XXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  const int status = waitStatus(start(args, out_fd, err_fd, env, exe.c_str()), timeout_s);
  CommandResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  close(out_fd);
  close(err_fd);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  unlink(out_path);
  unlink(err_path);
  return result;
}

int spawnTexbench(const std::vector<std::string>& args) {
  const int null = open("/dev/null", O_WRONLY);
  const pid_t pid = start(args, null, null, {});
  close(null);
  return pid;
}

int spawnTexbench(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                  const std::string& err_path, const std::string& exe) {
  const int null = open("/dev/null", O_WRONLY);
  const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t pid = start(args, null, err, env, exe.c_str());
  close(null);
  close(err);
  return pid;
}

int waitTexbench(int pid, int timeout_s) {
  const int status = waitStatus(pid, timeout_s);
  return WIFSIGNALED(status) ? -WTERMSIG(status) : WEXITSTATUS(status);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields{""};
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
          fields.back() += '"', ++i;
        else if (c == '"')
          quoted = false;
        else
          fields.back() += c;
      } else if (c == '"')
        quoted = true;
      else if (c == ',')
        fields.emplace_back();
      else
        fields.back() += c;
    }
    rows.push_back(fields);
  }
  return rows;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

void expectUsageError(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_EQ(err[0].rfind("texbench: ", 0), 0u) << err[0];
  EXPECT_NE(err[0].find(needle), std::string::npos) << err[0];
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::size_t col(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

SpinningCore::SpinningCore(int cpu) : pid_(fork()) {
  if (pid_ == 0) {
    if (cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(cpu, &set);
      sched_setaffinity(0, sizeof set, &set);
    }
    volatile unsigned spins = 0;
    while (true) spins = spins + 1;
  }
}

SpinningCore::~SpinningCore() { stop(); }

void SpinningCore::stop() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

std::size_t usableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return sched_getaffinity(0, sizeof set, &set) == 0 ? static_cast<std::size_t>(CPU_COUNT(&set)) : 1;
}

CommandResult compileExe(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                         int timeout_s) {
  return runBinary(TEXBENCH_COMPILE_BINARY, args, env, timeout_s);
}

std::string shimLibrary(std::string& why) {
  static std::string library, reason;
  static bool probed = false;
  if (!probed) {
    probed = true;
    if (!std::filesystem::exists(TEXBENCH_COMPILE_BINARY)) {
      reason = std::string("no texbench at ") + TEXBENCH_COMPILE_BINARY + " (scripts/test builds the release build first)";
      return "";
    }
    const CommandResult r = compileExe({"info", "--target", "tgl", "--json"});
    if (r.exit_code == 0)
      library = nlohmann::json::parse(r.out).value("drm_shim", "");
    else
      reason = r.err.empty() ? "texbench info --target tgl failed" : lines(r.err).back();
  }
  why = reason;
  return library;
}

std::set<std::string> reliefChangeHurtOn(const std::string& work, const std::vector<std::string>& compile_args) {
  namespace fs = std::filesystem;
  const std::string shaders = work + "/shaders";
  fs::create_directories(work);
  fs::copy(std::string(TEXBENCH_SOURCE_DIR) + "/shaders", shaders, fs::copy_options::recursive);
  const std::string frag = shaders + "/techniques/relief/relief.frag";
  std::string text = slurp(frag);
  const std::string last = "  frag_color = countedOr(vec4(shadeFound(uv, dx, dy, V, L, lit), 1.0));";
  if (text.find(last) == std::string::npos) {
    ADD_FAILURE() << "relief.frag's last line moved: update reliefChangeHurtOn";
    return {};
  }
  text.replace(text.find(last), last.size(),
               "  vec3 shaded = shadeFound(uv, dx, dy, V, L, lit);\n"
               "  for (int k = 0; k < 16; ++k) shaded = sin(shaded * 1.0001 + 0.5);\n"
               "  frag_color = countedOr(vec4(shaded, 1.0));");
  std::ofstream(frag) << text;
  std::vector<std::string> base = compile_args, current = compile_args;
  base.insert(base.end(), {"--out", work + "/base"});
  current.insert(current.end(), {"--shaders", shaders, "--out", work + "/current"});
  const CommandResult b = compileExe(base, {}, 300), c = compileExe(current, {}, 300);
  if (b.exit_code != 0 || c.exit_code != 0) {
    ADD_FAILURE() << "compile failed: " << b.err << c.err;
    return {};
  }
  const CommandResult r = compileExe({"compare", work + "/base", work + "/current", "--format", "json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  std::set<std::string> hurt_on;
  const nlohmann::json verdicts = nlohmann::json::parse(r.out);  // held: the loop reads into it
  for (const auto& v : verdicts["configs"]) {
    const std::string name = v["name"];
    if (name.rfind("relief:", 0) == 0) {
      EXPECT_EQ(v["verdict"], "hurt") << v.dump();
      hurt_on.insert(v["target"].get<std::string>());
    } else {
      EXPECT_EQ(v["verdict"], "unchanged") << v.dump();
    }
  }
  return hurt_on;
}

}  // namespace texbench::testing
