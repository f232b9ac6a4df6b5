// Processes taking turns (core/turns.hpp) with real child processes: the order of the turns
// (ABBA), a child that exits leaving the rotation, one that keeps its turn past its time limit,
// and the stop flag.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "core/turns.hpp"
#include "support/scratch_dir.hpp"

namespace texbench {
namespace {

class Turns : public testing::ScratchDir {
 protected:
  // A child that takes `n` turns, appending NAME<i> to the shared log in each.
  TurnChild child(const std::string& name, int n, const std::string& extra = "") {
    const std::string script = "for i in $(seq " + std::to_string(n) +
                               "); do dd bs=1 count=1 <&3 >/dev/null 2>&1; echo " + name + "$i >> " + path("order") +
                               "; " + extra + "printf d >&4; done";
    return {{"/bin/sh", "-c", script}, path(name + ".log"), 20};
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

TEST_F(Turns, TheStopFlagStopsEveryChild) {
  volatile std::sig_atomic_t stop = 1;
  const auto outcomes = runTakingTurns({child("A", 5, "sleep 5; "), child("B", 5)}, 0, &stop, 2);
  for (const ChildOutcome& o : outcomes) EXPECT_EQ(o.kind, ChildOutcome::Kind::stopped);
}

}  // namespace texbench
