// The machine's load per config (core/machine_load.hpp): /proc's formats parsed, other
// processes' CPU from the machine's and this process's, the busy tally and its warning, and a
// real meter that sees a busy child process.
#include <gtest/gtest.h>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "core/cpu_placement.hpp"
#include "core/errors.hpp"
#include "core/machine_load.hpp"

namespace texbench {
namespace {

TEST(MachineLoad, ProcStatsCpuLineGivesBusyAndTotalTicks) {
  // user nice system idle iowait irq softirq steal guest guest_nice, as Linux 6 writes them:
  // busy = 4705 + 150 + 1335 + 0 + 40 + 0 = 6230; total = busy + 362645 + 123 = 368998.
  const auto t = parseProcStat("cpu  4705 150 1335 362645 123 0 40 0 0 0\ncpu0 2352 75 667 181322 61 0 20 0 0 0\n");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->busy, 6230u);
  EXPECT_EQ(t->total, 368998u);
  // An old kernel's four fields.
  const auto old = parseProcStat("cpu 10 20 30 40\n");
  ASSERT_TRUE(old);
  EXPECT_EQ(old->busy, 60u);
  EXPECT_EQ(old->total, 100u);
  EXPECT_FALSE(parseProcStat(""));
  EXPECT_FALSE(parseProcStat("cpu0 1 2 3 4\n")) << "the aggregate line comes first";
  EXPECT_FALSE(parseProcStat("cpu 1 2 x 4\n"));
  EXPECT_FALSE(parseProcStat("cpu 1 2\n"));
}

TEST(MachineLoad, LoadAvgIsItsFirstField) {
  EXPECT_DOUBLE_EQ(parseLoadAvg("1.52 0.98 0.61 2/311 12345\n").value(), 1.52);
  EXPECT_FALSE(parseLoadAvg(""));
  EXPECT_FALSE(parseLoadAvg("busy"));
}

TEST(MachineLoad, OtherCpuIsTheMachinesBusyTimeLessOursPerSecond) {
  EXPECT_DOUBLE_EQ(otherCpu(3.0, 1.0, 2.0), 1.0) << "2 s of others' CPU in 2 s: one core";
  EXPECT_DOUBLE_EQ(otherCpu(1.0, 1.02, 1.0), 0.0) << "tick rounding never makes it negative";
  EXPECT_EQ(otherCpu(1.0, 0.5, 0.0), -1) << "no interval, no figure";
}

TEST(MachineLoad, TheTallyWarnsOnlyOfBusyConfigsAndNamesTheWorst) {
  BusyTally tally;
  tally.add(-1, -1);   // unknown
  tally.add(0.1, -1);  // quiet (a run from before other_cpu_own: the machine's load judges)
  tally.add(0.97, 0.02);  // a neighbour on the other CPU, this run pinned away from it: not busy
  EXPECT_EQ(tally.warning(3), "");
  tally.add(0.97, -1);
  tally.add(0.2, kBusyOtherCpu);  // its own CPUs taken: busy, whatever the machine's figure
  EXPECT_EQ(tally.busy, 2);
  const std::string w = tally.warning(4);
  EXPECT_NE(w.find("up to 0.97 cores of the CPUs texbench ran on while 2 of 4 configs"), std::string::npos) << w;
  EXPECT_NE(w.find("other_cpu_own"), std::string::npos);
  EXPECT_EQ(w.find('\n'), std::string::npos) << "one line";
}

TEST(MachineLoad, AMeterSeesAChildThatSpinsAndNotItsOwnWork) {
  // Our own spinning is ours; a child's is another process's. Generous bounds: the machine
  // may have other tenants, but a spinning child is most of a core over 0.6 s.
  const auto spin = [](double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    volatile unsigned x = 0;
    while (std::chrono::steady_clock::now() < end) x = x + 1;
  };
  LoadMeter alone(allowedCpus());
  alone.begin();
  spin(0.6);
  alone.end();
  const MachineLoad own = alone.result();
  ASSERT_GE(own.other_cpu, 0) << "/proc/stat is readable here";
  EXPECT_GE(own.load_avg, 0);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    spin(5);
    _exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  LoadMeter crowded(allowedCpus());
  crowded.begin();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  crowded.end();
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_GT(crowded.result().other_cpu, own.other_cpu + kBusyOtherCpu)
      << "alone " << own.other_cpu << ", beside a spinning child " << crowded.result().other_cpu;
}

TEST(MachineLoad, ANeighbourOnAnotherCpuIsTheMachinesLoadNotThisThreadsOwn) {
  // Issue 40: a run pinned away from a spinning neighbour was marked busy by the machine's
  // figure. Here a child spins on CPU 1 while a thread kept to CPU 0 measures: the machine's
  // other_cpu holds the child's core, other_cpu_own (CPU 0 alone) does not. Affinity is per
  // thread, so the test process's own placement is left as it was.
  const std::vector<int> cpus = allowedCpus();
  if (cpus.size() < 2) GTEST_SKIP() << "one CPU: nowhere to be away from";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    pinToCpus({cpus[1]});
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    volatile unsigned x = 0;
    while (std::chrono::steady_clock::now() < end) x = x + 1;
    _exit(0);
  }
  MachineLoad load;
  std::thread([&] {
    pinToCpus({cpus[0]});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    LoadMeter meter(allowedCpus());
    meter.begin();
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    meter.end();
    load = meter.result();
  }).join();
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  ASSERT_GE(load.other_cpu_own, 0) << "/proc/stat's cpuN lines are readable here";
  // Whatever else runs on CPU 0 is in both figures; the child's core only in the machine's.
  EXPECT_GT(load.other_cpu - load.other_cpu_own, 1 - kBusyOtherCpu)
      << "machine " << load.other_cpu << ", own CPU " << load.other_cpu_own;
}

TEST(CpuPlacement, CpuListsParseAndBadOnesAreRefusedByName) {
  EXPECT_EQ(parseCpuList("--cpus", "0"), std::vector<int>({0}));
  EXPECT_EQ(parseCpuList("--cpus", "0-1,3"), std::vector<int>({0, 1, 3}));
  EXPECT_EQ(parseCpuList("--cpus", "2,5-6"), std::vector<int>({2, 5, 6}));
  for (const char* bad : {"", "x", "1-0", "1,1", "3,1", "-1", "0,", "99999", "0.5"}) {
    try {
      parseCpuList("--cpus", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--cpus"), std::string::npos) << e.what();
    }
  }
}

TEST(CpuPlacement, AutoKeepsToTheCpusOtherProcessesLeave) {
  // Quiet (below a quarter of a core), unknown (-1) or one CPU to use: nothing pinned.
  EXPECT_FALSE(choosePlacement({0, 1}, {}, 0.24));
  EXPECT_FALSE(choosePlacement({0, 1}, {}, -1));
  EXPECT_FALSE(choosePlacement({3}, {{3, 1.0}}, 1.0));
  // One spinning core of two: the other one, llvmpipe in the calling thread.
  const auto one = choosePlacement({0, 1}, {{0, 1.0}, {1, 0.02}}, 0.98);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->cpus, std::vector<int>({1}));
  EXPECT_EQ(one->lp_threads, 0);
  // Equally busy: the lower number.
  EXPECT_EQ(choosePlacement({0, 1}, {{0, 0.5}, {1, 0.5}}, 1.0)->cpus, std::vector<int>({0}));
  // Eight CPUs: 0.3 and 1.2 cores take one (seven kept, seven threads), 1.3 two, 9 all but one.
  const std::vector<int> eight{0, 1, 2, 3, 4, 5, 6, 7};
  const std::map<int, double> busy{{2, 0.9}, {5, 0.4}, {6, 0.1}};
  EXPECT_EQ(choosePlacement(eight, busy, 0.3)->cpus, std::vector<int>({0, 1, 3, 4, 5, 6, 7}));
  EXPECT_EQ(choosePlacement(eight, busy, 0.3)->lp_threads, 7);
  EXPECT_EQ(choosePlacement(eight, busy, 1.2)->cpus.size(), 7u);
  EXPECT_EQ(choosePlacement(eight, busy, 1.3)->cpus, std::vector<int>({0, 1, 3, 4, 6, 7}));
  EXPECT_EQ(choosePlacement(eight, busy, 9)->cpus, std::vector<int>({0}));
  // The list as --cpus takes it back.
  EXPECT_EQ(cpuListText({0, 1, 3, 4, 5, 7}), "0-1,3-5,7");
  EXPECT_EQ(parseCpuList("--cpus", cpuListText({0, 1, 3, 4, 5, 7})), std::vector<int>({0, 1, 3, 4, 5, 7}));
  EXPECT_EQ(cpuListText({2}), "2");
}

TEST(MachineLoad, EachCpuLineOfProcStat) {
  const auto cpus = parseProcStatCpus(
      "cpu  10 0 5 100 0 0 0 0 0 0\ncpu0 4 0 2 50 0 0 0 0 0 0\ncpu1 6 0 3 50 1 0 0 0 0 0\ncpux 1 2 3 4\n"
      "intr 12345\ncpu12 1 1 1 1\n");
  ASSERT_EQ(cpus.size(), 3u);
  EXPECT_EQ(cpus.at(0).busy, 6u);
  EXPECT_EQ(cpus.at(0).total, 56u);
  EXPECT_EQ(cpus.at(1).total, 60u) << "iowait counts as not busy";
  EXPECT_EQ(cpus.at(12).busy, 3u);
  EXPECT_TRUE(parseProcStatCpus("garbage").empty());
  // The look itself: this process asleep, every CPU's share between 0 and 1.
  const LoadLook look = lookAtLoad(0.05);
  EXPECT_GE(look.other_cpu, 0);
  for (const auto& [cpu, share] : look.busy) {
    EXPECT_GE(share, 0) << cpu;
    EXPECT_LE(share, 1) << cpu;
  }
}

TEST(CpuPlacement, PinningToTheFirstCpuHoldsForTheProcess) {
  cpu_set_t before;
  ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
  pinToCpus({0});
  cpu_set_t now;
  ASSERT_EQ(sched_getaffinity(0, sizeof now, &now), 0);
  EXPECT_EQ(CPU_COUNT(&now), 1);
  EXPECT_TRUE(CPU_ISSET(0, &now));
  ASSERT_EQ(sched_setaffinity(0, sizeof before, &before), 0);  // the other tests run unpinned
  EXPECT_THROW(pinToCpus({CPU_SETSIZE - 1}), EnvironmentError) << "no machine here has that CPU";
}

}  // namespace
}  // namespace texbench
