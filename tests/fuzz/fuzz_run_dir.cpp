// A run directory as compare, merge, matrix and claims read it: meta.json, results.csv and
// samples.csv from one input, split at the first two lines that are exactly "@@" (an input
// without them is all meta.json), then readRun with and without the samples, and a run that
// reads merged as merge joins it (its totals summed: a -1 there was undefined behaviour).
#include "fuzz_input.hpp"
#include "report/csv_reader.hpp"
#include "report/run_merge.hpp"
#include "report/run_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string text = fuzz::text(data, size);
  std::string parts[3];
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t sep = k < 2 ? text.find("\n@@\n", start) : std::string::npos;
    // A part keeps the line end before its "@@": a file texbench wrote ends with one.
    parts[k] = text.substr(start, sep == std::string::npos ? std::string::npos : sep + 1 - start);
    if (sep == std::string::npos) break;
    start = sep + 4;
  }
  fuzz::refusedOrAccepted([&] { parseCsv(parts[1], "results.csv"); });
  const std::string dir = std::filesystem::path(fuzz::scratchFile("run/meta.json", parts[0])).parent_path();
  fuzz::scratchFile("run/results.csv", parts[1]);
  fuzz::scratchFile("run/samples.csv", parts[2]);
  fuzz::refusedOrAccepted([&] { mergeRuns({readRun(dir)}, true); });
  fuzz::refusedOrAccepted([&] { readRun(dir, Samples::skipped); });
  return 0;
}
