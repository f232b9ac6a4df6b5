#pragma once
// Runs the texbench binary as a user would, capturing stdout, stderr and the exit status.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace texbench::testing {

struct CommandResult {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string out;
  std::string err;
};

// Runs TEXBENCH_BINARY with `args`; `env` entries are set on top of the inherited environment.
// A timeout kills the process, so a hang fails the test instead of stalling the suite.
CommandResult runTexbench(const std::vector<std::string>& args,
                          const std::map<std::string, std::string>& env = {}, int timeout_s = 60);
// The same with another texbench executable (the compile tests' release build).
CommandResult runBinary(const std::string& exe, const std::vector<std::string>& args,
                        const std::map<std::string, std::string>& env = {}, int timeout_s = 60);

// The texbench the compile tests drive: this build's, or in the sanitizer build the release
// build's (Mesa's drm-shim does not read its platform under AddressSanitizer: tests/CMakeLists.txt).
CommandResult compileExe(const std::vector<std::string>& args, const std::map<std::string, std::string>& env = {},
                         int timeout_s = 60);
// The drm-shim's path as `info --target tgl` reports it; "" with the reason in `why` where the
// compile targets cannot run here (the tests that need them skip, naming it).
std::string shimLibrary(std::string& why);

// Starts TEXBENCH_BINARY with `args` in the background, stdout and stderr to /dev/null, for tests
// that signal it mid-run; waitTexbench returns its exit status, or -signal when a signal ended
// it, killing it after `timeout_s`.
int spawnTexbench(const std::vector<std::string>& args);
int waitTexbench(int pid, int timeout_s = 120);
// The same with `env` on top of the inherited environment and stderr into the file `err_path`
// (the line a signalled texbench says), started from `exe` (the compile tests' build, say).
int spawnTexbench(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                  const std::string& err_path, const std::string& exe = TEXBENCH_BINARY);

// A small RFC 4180 reader of its own (line by line: no quoted line breaks), so the tests check
// texbench's CSV with code that is not texbench's.
std::vector<std::vector<std::string>> readCsv(const std::string& path);

// A whole file as bytes ("" when it cannot be read: the caller's expectation then fails).
std::string slurp(const std::string& path);

// Lines of text without the trailing newline.
std::vector<std::string> lines(const std::string& text);

// A JSON file texbench wrote, parsed (throws, failing the test, on garbage).
nlohmann::json readJson(const std::string& path);

// The index of column `name` in a CSV header; a failed expectation (and the size) when absent.
std::size_t col(const std::vector<std::string>& header, const std::string& name);

// `args` followed by `more`: a command line from shared pieces.
std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more);

// A child process that spins on one core for as long as it lives: the busy neighbour of the
// load and placement tests; on CPU `cpu` alone where given. Killed and reaped when it goes out
// of scope; `started()` is false where fork failed.
class SpinningCore {
 public:
  explicit SpinningCore(int cpu = -1);
  ~SpinningCore();
  SpinningCore(const SpinningCore&) = delete;
  SpinningCore& operator=(const SpinningCore&) = delete;
  bool started() const { return pid_ > 0; }
  void stop();  // kill and reap it now (the destructor's work, earlier)

 private:
  int pid_ = -1;
};

// The CPUs this test process may use (texbench started from it sees the same affinity).
std::size_t usableCpus();

// The bad-input contract: not killed, exit 2, nothing on stdout, exactly one line on stderr
// starting "texbench: " and containing `needle`.
void expectUsageError(const CommandResult& r, const std::string& needle);

// The compile gate against a real shader change, as the compile tests judge it on every maker:
// texbench's shaders/ copied into WORK/shaders with relief's fragment shader given 16 more sines
// at its end, `compile COMPILE_ARGS` (a suite, a filter, targets) run on both trees into
// WORK/base and WORK/current, and `compare` of the two, which must exit 1 with every config not
// relief's unchanged and every relief config hurt. Returns the targets relief was hurt on.
std::set<std::string> reliefChangeHurtOn(const std::string& work, const std::vector<std::string>& compile_args);

}  // namespace texbench::testing
