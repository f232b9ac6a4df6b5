#pragma once
// `texbench claims`' outputs: text for a terminal, markdown for a README or a CI summary, JSON
// for scripts.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/claims.hpp"

namespace texbench {

// `labels`: one per run, the column each run's verdicts stand under.
std::string claimsText(const std::vector<Claim>& claims, const std::vector<std::string>& labels);
std::string claimsMarkdown(const std::vector<Claim>& claims, const std::vector<std::string>& labels);
nlohmann::ordered_json claimsJson(const std::vector<Claim>& claims, const std::vector<std::string>& labels,
                                  const std::vector<std::string>& dirs);

}  // namespace texbench
