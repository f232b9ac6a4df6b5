#include "analysis/claims_report.hpp"

namespace texbench {
namespace {

constexpr const char* kSource =
    "the thesis: A. Andreadis, \"Μελέτη Τεχνικών Υφής (Texture Mapping)\", University of Thessaly, 2006";

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string claimsText(const std::vector<Claim>& claims, const std::vector<std::string>& labels) {
  std::string out = "Claims of " + std::string(kSource) + "\n";
  int n = 0;
  for (const Claim& c : claims) {
    out += "\n" + std::to_string(++n) + ". " + c.statement + " [" + c.id + "]\n   test: " + c.test + "\n";
    for (std::size_t k = 0; k < c.runs.size() && k < labels.size(); ++k)
      out += "   " + labels[k] + ": " + c.runs[k].verdict + ". " + c.runs[k].figures + "\n";
  }
  return out;
}

std::string claimsMarkdown(const std::vector<Claim>& claims, const std::vector<std::string>& labels) {
  std::string out = "| claim |";
  for (const std::string& l : labels) out += " " + cell(l) + " |";
  out += "\n|---|";
  for (std::size_t k = 0; k < labels.size(); ++k) out += "---|";
  out += "\n";
  for (const Claim& c : claims) {
    out += "| " + cell(c.statement) + " |";
    for (const ClaimOnRun& r : c.runs) {
      std::string v = "**" + r.verdict + "**";
      if (r.estimate.present)
        v += r.estimate.low == r.estimate.high
                 ? " " + cell(r.figures.substr(0, r.figures.find(" (")))
                 : " " + cell(r.figures.substr(0, r.figures.find(", geometric")));
      else
        v += " (" + cell(r.missing) + ")";
      out += " " + v + " |";
    }
    out += "\n";
  }
  out += "\nHow each is tested:\n\n";
  for (const Claim& c : claims) out += "- " + cell(c.statement) + ": " + c.test + ".\n";
  return out;
}

nlohmann::ordered_json claimsJson(const std::vector<Claim>& claims, const std::vector<std::string>& labels,
                                  const std::vector<std::string>& dirs) {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < labels.size(); ++k) runs.push_back({{"label", labels[k]}, {"dir", dirs[k]}});
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Claim& c : claims) {
    nlohmann::ordered_json per = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < c.runs.size(); ++k) {
      const ClaimOnRun& r = c.runs[k];
      nlohmann::ordered_json j{
          {"run", k < labels.size() ? labels[k] : ""}, {"verdict", r.verdict}, {"figures", r.figures}};
      if (r.estimate.present)
        j["estimate"] = {{"value", r.estimate.value}, {"low", r.estimate.low}, {"high", r.estimate.high}};
      if (!r.missing.empty()) j["missing"] = r.missing;
      per.push_back(std::move(j));
    }
    list.push_back({{"id", c.id}, {"statement", c.statement}, {"test", c.test}, {"runs", per}});
  }
  return {{"source", kSource}, {"runs", runs}, {"claims", list}};
}

}  // namespace texbench
