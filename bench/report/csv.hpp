#pragma once
// CSV as RFC 4180 has it: fields quoted when they hold a comma, a quote or a line break
// (config names do: steps=16,5). Rows go out as they are made and are flushed, so an interrupted
// run leaves every row it finished.
#include <fstream>
#include <string>
#include <vector>

#include "suite/result.hpp"

namespace texbench {

std::string csvField(const std::string& value);
// A number as the reports write it: printf's `fmt` (six significant digits by default).
std::string formatNumber(double v, const char* fmt = "%.6g");
std::string csvRow(const std::vector<std::string>& fields);

// results.csv's columns, in order (docs/outputs.md documents each).
const std::vector<std::string>& resultColumns();
// How many of resultColumns() every results.csv has (through ssim); the rest came later and a
// reader takes them when present, so older run directories still read.
std::size_t requiredResultColumns();
std::vector<std::string> resultFields(const ConfigResult& r);

class CsvFile {
 public:
  // Creates (truncates) the file and writes the header. Throws UsageError if it cannot.
  CsvFile(const std::string& path, const std::vector<std::string>& header);
  // Appends one row and flushes it. A row that cannot be written whole (a full disk) is cut
  // off again, so the file ends at its last whole row, and WriteError is thrown.
  void row(const std::vector<std::string>& fields);

 private:
  std::string path_;
  std::ofstream out_;
  std::uintmax_t whole_ = 0;  // bytes up to the end of the last whole row
};

// samples.csv: config, frame (from 0 within each repetition), cpu_ms, gpu_ms (empty where none),
// repetition (0-based launch), round (the interleaving round; empty when unknown).
const std::vector<std::string>& sampleColumns();
// rounds.csv: a row a round of a run-wide interleave (round, chunk, configs drawn, start_s since
// the chunk's first round, speed_index).
const std::vector<std::string>& roundColumns();
void writeSamples(CsvFile& file, const ConfigResult& r);

}  // namespace texbench
