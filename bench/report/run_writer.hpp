#pragma once
// Writes a run directory: meta.json, results.csv, samples.csv and results.json, kept valid at
// every moment so that an interrupted or killed run leaves files that parse and hold what
// finished. CSV rows are appended and flushed as each result arrives; the JSON files are rewritten
// whole through a temporary and a rename. `texbench run` (one process or many) and
// `texbench merge` both write through here.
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
  void finish(const std::string& status, const nlohmann::ordered_json& extra);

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
  std::size_t done_ = 0;
  int failed_ = 0, skipped_ = 0;
};

}  // namespace texbench
