#pragma once
// Writes a run directory: meta.json, results.csv, samples.csv and results.json, kept valid at
// every moment so that an interrupted or killed run leaves files that parse and hold what
// finished. CSV rows are appended and flushed as each result arrives; the JSON files are rewritten
// whole through a temporary and a rename. `texbench run` (one process or many) and
// `texbench merge` both write through here. At the end, results.csv and results.json are
// rewritten once with each config's relative cost, which needs every config's rounds.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/csv.hpp"
#include "suite/result.hpp"

namespace texbench {

class RunWriter {
 public:
  // Creates the files in `dir` (which must exist): meta.json with status "running", the CSV
  // headers, results.json with its context and no entries. Throws UsageError if it cannot.
  RunWriter(const std::string& dir, nlohmann::ordered_json meta);

  void add(const ConfigResult& r);

  // Rewrites meta.json with the final status ("complete", "interrupted"), configs_done and
  // the fields of `extra` (which replace fields of the same name), and results.json's context;
  // writes fits.csv (the step and tessellation sweeps' lines) and adds their entries to
  // results.json.
  //
  // Where meta.json's interleave.rounds_shared is set (texbench run), first the relative costs
  // (suite/relative_cost.hpp) over every result added, round by round where the rounds were
  // shared by the configs (a run-wide interleave) and from each config's own level where not,
  // against meta.json's `reference` when it names one: results.csv and results.json are
  // rewritten whole with them (through a temporary and a rename), rounds.csv is written from
  // `log` and the speed index, and meta.json gets `speed` (summariseSpeed).
  void finish(const std::string& status, const nlohmann::ordered_json& extra, const RunLog& log = {});

  // How far the machine's speed moved over the run, as finish found it (rounds 0 before).
  double speedSpread() const { return speed_spread_; }
  int speedRounds() const { return speed_rounds_; }

  std::size_t done() const { return done_; }
  int failed() const { return failed_; }
  int skipped() const { return skipped_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  nlohmann::ordered_json meta_;
  std::optional<CsvFile> results_, samples_;  // opened after meta.json, in that order
  nlohmann::ordered_json json_;
  std::vector<ConfigResult> results_seen_;  // for the fits, which need every config of a sweep
  double speed_spread_ = 0;
  int speed_rounds_ = 0;
  std::size_t done_ = 0;
  int failed_ = 0, skipped_ = 0;
};

}  // namespace texbench
