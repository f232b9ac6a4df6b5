#include "report/run_writer.hpp"

#include "suite/fits.hpp"
#include "core/atomic_file.hpp"
#include "report/fits_report.hpp"
#include "report/json_report.hpp"
#include "report/run_reader.hpp"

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

void RunWriter::finish(const std::string& status, const nlohmann::ordered_json& extra) {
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
