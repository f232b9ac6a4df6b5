#pragma once
// What a frontier says, as `texbench claims FRONTIER_DIR` states it: the techniques never on any
// source's frontier, each ladder's knee (the budget past which PSNR stops rising, and what the
// budgets past it cost on each source), and which loop form each source's frontier picks. Pure:
// a frontier report in, findings out, each with the figures that make it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/frontier.hpp"

namespace texbench {

// A budget past which the best PSNR any higher budget reaches is less than this above its own
// is the knee (dB): below what the eye and SSIM tell apart in these scenes.
inline constexpr double kKneeDb = 0.5;

struct FrontierFinding {
  std::string id;         // "never-on-frontier", "knee", "form-picked": stable, for scripts
  std::string scene;      // "" when it holds over every scene
  std::string source;     // "" when it holds over every source
  std::string statement;  // the finding in words
  std::string figures;    // what was measured
};

// Each finding at the view every source's page shows: the summary over views where there is
// one, else each view.
std::vector<FrontierFinding> frontierFindings(const FrontierReport& report);

std::string frontierFindingsText(const std::vector<FrontierFinding>& findings, bool markdown);
nlohmann::ordered_json frontierFindingsJson(const std::vector<FrontierFinding>& findings);

}  // namespace texbench
