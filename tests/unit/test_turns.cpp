// Processes taking turns (core/turns.hpp) with real child processes: the order of the turns
// (ABBA), a child that exits leaving the rotation, one that keeps its turn past its time limit,
// the stop flag, and units: a child that ends one waits for the others to end it too.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/turns.hpp"
#include "support/scratch_dir.hpp"

namespace texbench {
namespace {

class Turns : public testing::ScratchDir {
 protected:
  // A child that takes `n` turns, appending NAME<i> to the shared log in each.
  TurnChild child(const std::string& name, int n, const std::string& extra = "") {
    return units(name, std::string(static_cast<std::size_t>(n), 'd'), extra);
  }
  // A child whose i-th turn ends with gives[i]: d (a turn) or u (a unit's last turn).
  TurnChild units(const std::string& name, const std::string& gives, const std::string& extra = "") {
    std::string list;
    for (char c : gives) list += std::string(1, c) + " ";
    const std::string script = "i=0; for g in " + list + "; do i=$((i+1)); dd bs=1 count=1 <&3 >/dev/null 2>&1; echo " +
                               name + "$i >> " + path("order") + "; " + extra + "printf $g >&4; done";
    return {{"/bin/sh", "-c", script}, path(name + ".log"), 20, {}};
  }
  std::string order() {
    std::ifstream in(path("order"));
    std::string all, line;
    while (std::getline(in, line)) all += line + " ";
    return all;
  }
};

}  // namespace

TEST_F(Turns, EachWorksAloneInABBAOrder) {
  const auto outcomes = runTakingTurns({child("A", 3), child("B", 3)}, 0, nullptr);
  EXPECT_EQ(order(), "A1 B1 B2 A2 A3 B3 ");
  for (const ChildOutcome& o : outcomes) EXPECT_TRUE(o.ok()) << o.describe();
}

TEST_F(Turns, TheOtherGoesFirstWhenAskedAndAChildThatEndsLeavesTheRotation) {
  const auto outcomes = runTakingTurns({child("A", 1), child("B", 4)}, 1, nullptr);
  EXPECT_EQ(order(), "B1 A1 B2 B3 B4 ");
  EXPECT_TRUE(outcomes[0].ok());
  EXPECT_TRUE(outcomes[1].ok());
}

TEST_F(Turns, AChildKeepingItsTurnTooLongIsKilled) {
  TurnChild slow = child("A", 2, "sleep 30; ");
  slow.timeout_s = 1;
  const auto outcomes = runTakingTurns({slow, child("B", 2)}, 0, nullptr);
  EXPECT_EQ(outcomes[0].kind, ChildOutcome::Kind::timed_out);
  EXPECT_TRUE(outcomes[1].ok()) << "the other goes on";
  EXPECT_EQ(order(), "A1 B1 B2 ");
}

TEST_F(Turns, AChildThatEndsAUnitWaitsUntilEveryOtherHasEndedItThenTheOtherStartsTheNext) {
  // A ends its first unit at its 2nd turn, B at its 3rd: B takes the 3rd alone. Then B starts
  // unit 2 (the first side alternates by unit), and A's exit after unit 2 lets B finish alone.
  std::vector<std::pair<std::size_t, std::size_t>> ended;
  const auto outcomes = runTakingTurns({units("A", "du"), units("B", "ddudu")}, 0, nullptr, 10,
                                       [&](std::size_t c, std::size_t n) { ended.emplace_back(c, n); });
  EXPECT_EQ(order(), "A1 B1 B2 A2 B3 B4 B5 ");
  for (const ChildOutcome& o : outcomes) EXPECT_TRUE(o.ok()) << o.describe();
  const std::vector<std::pair<std::size_t, std::size_t>> expected{{0, 1}, {1, 1}, {1, 2}};
  EXPECT_EQ(ended, expected);
}

TEST_F(Turns, BothStartEachUnitTogetherTheSideFirstAlternating) {
  // Two units of two turns each on both sides: A B | B A (B first in unit 2), ABBA within each.
  const auto outcomes = runTakingTurns({units("A", "dudu"), units("B", "dudu")}, 0, nullptr);
  EXPECT_EQ(order(), "A1 B1 B2 A2 B3 A3 A4 B4 ");
  for (const ChildOutcome& o : outcomes) EXPECT_TRUE(o.ok()) << o.describe();
}

TEST_F(Turns, AUnitPastItsOwnTimeLimitIsKilledAndTheOtherGoesOn) {
  // A's second unit sleeps past its 1 s limit (the launch's own limit, 20 s, is far off).
  TurnChild slow = units("A", "duu", "[ $i = 3 ] && sleep 30; ");
  slow.unit_timeouts_s = {10, 1, 10};
  const auto outcomes = runTakingTurns({slow, units("B", "dudu")}, 0, nullptr);
  EXPECT_EQ(outcomes[0].kind, ChildOutcome::Kind::timed_out);
  EXPECT_LT(outcomes[0].seconds, 10) << "the unit's limit, not the launch's";
  EXPECT_TRUE(outcomes[1].ok()) << "the other goes on";
  EXPECT_EQ(order(), "A1 B1 B2 A2 B3 A3 B4 ");
}

TEST_F(Turns, TogetherEveryChildWorksItsTurnAtTheSameTimeAndTheNextStartsWhenAllHaveEnded) {
  // ab --duet: each child logs NAME<i> as its turn starts and NAME<i>- 0.4 s later as it ends.
  // Turn i of both children overlap (both started before either ended), and no turn i + 1 starts
  // before both turns i have ended; A's first unit ends at its 2nd turn, B's at its 3rd, so B
  // works its 3rd alone and both start unit 2 together.
  const auto timed = [&](const std::string& name, const std::string& gives) {
    return units(name, gives, "sleep 0.4; echo " + name + "$i- >> " + path("order") + "; ");
  };
  const auto outcomes = runTakingTurns({timed("A", "dud"), timed("B", "ddud")}, 0, nullptr, 10, {}, TurnOrder::together);
  for (const ChildOutcome& o : outcomes) EXPECT_TRUE(o.ok()) << o.describe();
  std::istringstream events(order());
  std::vector<std::string> seen;
  for (std::string e; events >> e;) seen.push_back(e);
  const auto at = [&](const std::string& e) {
    const auto it = std::find(seen.begin(), seen.end(), e);
    EXPECT_NE(it, seen.end()) << e << " never happened: " << order();
    return it - seen.begin();
  };
  // Turns worked together: A1 with B1, A2 with B2, then B3 alone, then A3 with B4.
  const std::vector<std::vector<std::string>> rounds{{"A1", "B1"}, {"A2", "B2"}, {"B3"}, {"A3", "B4"}};
  for (std::size_t r = 0; r < rounds.size(); ++r) {
    for (const std::string& a : rounds[r])
      for (const std::string& b : rounds[r]) EXPECT_LT(at(a), at(b + "-")) << a << " starts before " << b << " ends: " << order();
    if (r + 1 == rounds.size()) continue;
    for (const std::string& a : rounds[r])
      for (const std::string& b : rounds[r + 1]) EXPECT_LT(at(a + "-"), at(b)) << a << " ends before " << b << ": " << order();
  }
}

TEST_F(Turns, TheStopFlagStopsEveryChild) {
  volatile std::sig_atomic_t stop = 1;
  const auto outcomes = runTakingTurns({child("A", 5, "sleep 5; "), child("B", 5)}, 0, &stop, 2);
  for (const ChildOutcome& o : outcomes) EXPECT_EQ(o.kind, ChildOutcome::Kind::stopped);
}

}  // namespace texbench
