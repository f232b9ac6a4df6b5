#include "report/machine.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "report/build_commit.hpp"

#ifndef TEXBENCH_BUILD_TYPE
#define TEXBENCH_BUILD_TYPE "unknown"
#endif

namespace texbench {
namespace {

std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string cpuField(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "";
}

nlohmann::ordered_json caches() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const std::filesystem::path base("/sys/devices/system/cpu/cpu0/cache");
  std::error_code ec;
  for (int i = 0; i < 8; ++i) {
    const auto dir = base / ("index" + std::to_string(i));
    if (!std::filesystem::exists(dir, ec)) break;
    std::string size = firstLine((dir / "size").string());
    long bytes = 0;
    if (!size.empty())
      bytes = std::stol(size) * (size.back() == 'K' ? 1024 : size.back() == 'M' ? 1 << 20 : 1);
    out.push_back({{"type", firstLine((dir / "type").string())},
                   {"level", std::atoi(firstLine((dir / "level").string()).c_str())},
                   {"size", bytes},
                   {"num_sharing", 0}});
  }
  return out;
}

}  // namespace

nlohmann::ordered_json machineInfo() {
  utsname u{};
  uname(&u);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  const std::string mhz = cpuField("cpu MHz");
  const BuildCommit commit = buildCommit();
  nlohmann::ordered_json m = {{"date", utcNowIso()},
          {"host", host},
          {"os", std::string(u.sysname) + " " + u.release},
          {"os_release", firstLine("/etc/debian_version")},
          {"cpu_model", cpuField("model name")},
          {"cores", std::thread::hardware_concurrency()},
          {"cpu_mhz", mhz.empty() ? 0.0 : std::stod(mhz)},
          {"caches", caches()},
          {"load_avg", {load[0], load[1], load[2]}},
          {"git_commit", std::string(commit.id)},
          {"git_dirty", commit.dirty},
          {"git_commit_time", std::string(commit.time)},
          {"build_type", TEXBENCH_BUILD_TYPE},
          {"texbench_version", TEXBENCH_VERSION}};
#ifdef TEXBENCH_TEST_EXTRA_ALU_TECHNIQUE
  // A test-only build (docs/gate.md): its numbers are never a release's.
  m["test_extra_alu"] = {{"technique", TEXBENCH_TEST_EXTRA_ALU_TECHNIQUE}, {"steps", TEXBENCH_TEST_EXTRA_ALU_STEPS}};
#endif
  return m;
}

std::string utcNowIso() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

std::string newRunId() {
  std::random_device random;  // /dev/urandom: two runs started at once still differ
  std::string id;
  for (int i = 0; i < 4; ++i) {
    char part[9];
    std::snprintf(part, sizeof part, "%08x", static_cast<unsigned>(random()));
    id += part;
  }
  return id;
}

}  // namespace texbench
