#include "report/run_writer.hpp"

#include "suite/fits.hpp"
#include "core/atomic_file.hpp"
#include "report/fits_report.hpp"
#include "report/json_report.hpp"
#include "report/run_reader.hpp"
#include "suite/relative_cost.hpp"

#include <map>

namespace texbench {

RunWriter::RunWriter(const std::string& dir, nlohmann::ordered_json meta)
    : dir_(dir), meta_(std::move(meta)) {
  meta_["schema"] = kRunSchema;  // of the run directory's files; every reader refuses others (run_reader)
  meta_["status"] = "running";
  writeJsonAtomically(dir_ + "/meta.json", meta_);
  results_.emplace(dir_ + "/results.csv", resultColumns());
  samples_.emplace(dir_ + "/samples.csv", sampleColumns());
  json_ = {{"context", benchmarkContext(meta_)}, {"benchmarks", nlohmann::ordered_json::array()}};
  writeJsonAtomically(dir_ + "/results.json", json_);
}

void RunWriter::add(const ConfigResult& r) {
  results_->row(resultFields(r));
  writeSamples(*samples_, r);
  for (auto& e : benchmarkEntries(r)) json_["benchmarks"].push_back(std::move(e));
  writeJsonAtomically(dir_ + "/results.json", json_);
  results_seen_.push_back(r);
  ++done_;
  failed_ += r.status == Status::failed ? 1 : 0;
  skipped_ += r.status == Status::skipped ? 1 : 0;
}

namespace {

int referenceIndex(const std::vector<ConfigResult>& results, const nlohmann::ordered_json& meta) {
  if (!meta.contains("reference") || !meta["reference"].is_string()) return -1;
  const std::string name = meta["reference"].get<std::string>();
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].spec.name == name) return static_cast<int>(i);
  return -1;
}

// rounds.csv: one row a round of the run-wide interleave, its speed index where the fit has it.
std::string roundsCsv(const RunLog& log, const std::vector<RoundSpeed>& speed) {
  std::map<int, double> index;
  for (const RoundSpeed& r : speed)
    if (r.repetition == 0) index[r.round] = r.speed_index;
  std::string out = csvRow(roundColumns());
  for (const RoundLog& r : log.rounds) {
    const auto it = index.find(r.round);
    out += csvRow({std::to_string(r.round), std::to_string(r.chunk), std::to_string(r.configs),
                   formatNumber(r.start_s, "%.4f"), it != index.end() ? formatNumber(it->second, "%.6f") : ""});
  }
  return out;
}

}  // namespace

void RunWriter::finish(const std::string& status, const nlohmann::ordered_json& extra, const RunLog& log) {
  const nlohmann::ordered_json* interleave = meta_.contains("interleave") ? &meta_["interleave"] : nullptr;
  if (interleave && interleave->is_object() && interleave->contains("rounds_shared") &&
      (*interleave)["rounds_shared"].is_boolean()) {
    const bool shared = (*interleave)["rounds_shared"].get<bool>();
    const auto seed = meta_.contains("seed") && meta_["seed"].is_number_unsigned() ? meta_["seed"].get<std::uint64_t>() : 1;
    const std::vector<RoundSpeed> speed = relativeCosts(results_seen_, referenceIndex(results_seen_, meta_), seed, shared);
    const SpeedSummary sum = summariseSpeed(speed);
    speed_spread_ = sum.spread;
    speed_rounds_ = sum.rounds;
    meta_["speed"] = {{"rounds", sum.rounds}, {"min", sum.min}, {"max", sum.max}, {"p5", sum.p5},
                      {"p95", sum.p95}, {"spread", sum.spread}, {"warned", sum.spread > kSpeedMovedWarning}};
    // The rows as they were appended, now with their relative costs: one rename, so a reader
    // sees either the appended file or the final one.
    std::string csv = csvRow(resultColumns());
    nlohmann::ordered_json benchmarks = nlohmann::ordered_json::array();
    for (const ConfigResult& r : results_seen_) {
      csv += csvRow(resultFields(r));
      for (auto& e : benchmarkEntries(r)) benchmarks.push_back(std::move(e));
    }
    results_.reset();
    writeFileAtomically(dir_ + "/results.csv", csv);
    json_["benchmarks"] = std::move(benchmarks);
    writeFileAtomically(dir_ + "/rounds.csv", roundsCsv(log, speed));
  }
  meta_["status"] = status;
  meta_["configs_done"] = done_;
  for (const auto& [k, v] : extra.items()) meta_[k] = v;
  writeJsonAtomically(dir_ + "/meta.json", meta_);
  // `extra` may correct what the context said (texbench ab learns each side's driver and size
  // from its children), and results.json's context is a view of meta.
  json_["context"] = benchmarkContext(meta_);
  const auto seed =
      meta_.contains("seed") && meta_["seed"].is_number_unsigned() ? meta_["seed"].get<std::uint64_t>() : 1;
  const std::vector<SweepFit> fits = fitSweeps(results_seen_, seed);
  results_seen_.clear();
  writeFileAtomically(dir_ + "/fits.csv", fitsCsv(fits));
  for (auto& e : fitEntries(fits)) json_["benchmarks"].push_back(std::move(e));
  writeJsonAtomically(dir_ + "/results.json", json_);
}

}  // namespace texbench
