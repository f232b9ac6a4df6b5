#include "core/machine_load.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace texbench {
namespace {

std::string slurp(const char* path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return in ? ss.str() : std::string();
}

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::optional<CpuTicks> parseProcStat(std::string_view text) {
  if (!text.starts_with("cpu ")) return std::nullopt;
  const std::string_view line = text.substr(0, text.find('\n'));
  std::vector<std::uint64_t> v;
  std::size_t pos = 4;
  while (pos < line.size()) {
    while (pos < line.size() && line[pos] == ' ') ++pos;
    if (pos == line.size()) break;
    std::uint64_t x = 0;
    const auto [end, ec] = std::from_chars(line.data() + pos, line.data() + line.size(), x);
    if (ec != std::errc()) return std::nullopt;
    v.push_back(x);
    pos = static_cast<std::size_t>(end - line.data());
  }
  // user nice system idle iowait irq softirq steal [guest guest_nice]: at least the first four.
  if (v.size() < 4) return std::nullopt;
  v.resize(std::max<std::size_t>(v.size(), 8), 0);
  CpuTicks t;
  t.busy = v[0] + v[1] + v[2] + v[5] + v[6] + v[7];
  t.total = t.busy + v[3] + v[4];
  return t;
}

std::map<int, CpuTicks> parseProcStatCpus(std::string_view text) {
  std::map<int, CpuTicks> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.size() < 5 || !line.starts_with("cpu") || line[3] < '0' || line[3] > '9') continue;
    int n = 0;
    const auto [after, ec] = std::from_chars(line.data() + 3, line.data() + line.size(), n);
    if (ec != std::errc() || after == line.data() + line.size() || *after != ' ') continue;
    // The same fields as the aggregate line: parse it as one.
    const std::string as_total = "cpu " + std::string(line.substr(static_cast<std::size_t>(after - line.data())));
    if (const std::optional<CpuTicks> t = parseProcStat(as_total)) out[n] = *t;
  }
  return out;
}

LoadLook lookAtLoad(double seconds) {
  LoadLook look;
  const std::string before = slurp("/proc/stat");
  LoadMeter meter({});  // the machine's load only
  meter.begin();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  meter.end();
  const std::string after = slurp("/proc/stat");
  look.other_cpu = meter.result().other_cpu;
  const std::map<int, CpuTicks> a = parseProcStatCpus(before), b = parseProcStatCpus(after);
  for (const auto& [cpu, t] : b) {
    const auto it = a.find(cpu);
    if (it == a.end() || t.total <= it->second.total) continue;
    look.busy[cpu] = static_cast<double>(t.busy - it->second.busy) / static_cast<double>(t.total - it->second.total);
  }
  return look;
}

std::optional<double> parseLoadAvg(std::string_view text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end == text.data() || x < 0) return std::nullopt;
  return x;
}

double otherCpu(double machine_busy_s, double own_cpu_s, double wall_s) {
  if (!(wall_s > 0)) return -1;
  return std::max(0.0, machine_busy_s - own_cpu_s) / wall_s;
}

void BusyTally::add(double other_cpu, double other_cpu_own) {
  if (!measuredBusy(other_cpu, other_cpu_own)) return;
  ++busy;
  worst = std::max(worst, busyFigure(other_cpu, other_cpu_own));
}

std::string BusyTally::warning(int configs) const {
  if (busy == 0) return "";
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.2f", worst);
  return "warning: the machine was busy: other processes took up to " + std::string(worst_text) +
         " cores of the CPUs texbench ran on while " + std::to_string(busy) + " of " + std::to_string(configs) +
         " configs were measured (other_cpu_own in results.csv); their times are less trustworthy: "
         "measure on a quiet machine, or keep clear of the other load with --cpus and --lp-threads "
         "(docs/timing.md, Busy machines); texbench ab's paired turns share what load there is";
}

LoadMeter::Reading LoadMeter::read() const {
  Reading r;
  const std::string stat = slurp("/proc/stat");
  r.ticks = parseProcStat(stat);
  const std::map<int, CpuTicks> cpus = parseProcStatCpus(stat);
  std::uint64_t own = 0;
  bool all_there = !own_cpus_.empty();
  for (const int c : own_cpus_) {
    const auto it = cpus.find(c);
    if (it == cpus.end()) all_there = false;
    else own += it->second.busy;
  }
  if (all_there) r.own_cpus_busy = own;
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) == 0)
    r.own_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
              static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
  r.wall_s = nowSeconds();
  return r;
}

void LoadMeter::begin() { start_ = read(); }

void LoadMeter::end() {
  const Reading stop = read();
  if (!start_.ticks || !stop.ticks) {
    known_ = false;
    return;
  }
  const double ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  busy_s_ += static_cast<double>(stop.ticks->busy - start_.ticks->busy) / ticks_per_s;
  if (start_.own_cpus_busy && stop.own_cpus_busy && *stop.own_cpus_busy >= *start_.own_cpus_busy)
    own_cpus_busy_s_ += static_cast<double>(*stop.own_cpus_busy - *start_.own_cpus_busy) / ticks_per_s;
  else
    own_known_ = false;
  own_s_ += stop.own_s - start_.own_s;
  wall_s_ += stop.wall_s - start_.wall_s;
}

MachineLoad LoadMeter::result() const {
  MachineLoad load;
  if (known_ && wall_s_ > 0) load.other_cpu = otherCpu(busy_s_, own_s_, wall_s_);
  if (known_ && own_known_ && wall_s_ > 0) load.other_cpu_own = otherCpu(own_cpus_busy_s_, own_s_, wall_s_);
  load.load_avg = parseLoadAvg(slurp("/proc/loadavg")).value_or(-1);
  return load;
}

}  // namespace texbench
