// A history file (texbench history's SQLite database), as every history command reads it: opened
// (its header, application id and schema checked, an older schema migrated, every column of
// every table checked in SQL and bounded by what it can be: issue 42's hand edits, issue 47's
// 1e308 loads), checked as `history check` does (copied into memory, never written), read whole
// with every column type-checked, appended to as `history add` does (with a point whose numbers
// come from the input's last bytes: the add-time check of the same bounds), analysed (commit
// order, points pooled, change points), and written out as the reports and the page's data.
// SQLite itself judges the file's pages; what is fuzzed is texbench's reading of what SQLite
// hands back from a file anyone may have written.
#include <cstring>
#include <filesystem>

#include "fuzz_input.hpp"
#include "history/history_changes.hpp"
#include "history/history_db.hpp"
#include "history/history_report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace texbench;
  const std::string file = fuzz::scratchFile("history.sqlite", fuzz::text(data, size));
  for (const char* leftover : {"-wal", "-shm", "-journal"}) std::filesystem::remove(file + leftover);
  // The last 20 bytes as a point's numbers (whatever the file's bytes say otherwise).
  double load = -1, other = -1;
  std::int32_t repetitions = 1;
  if (size >= 20) {
    std::memcpy(&load, data + size - 20, 8);
    std::memcpy(&other, data + size - 12, 8);
    std::memcpy(&repetitions, data + size - 4, 4);
  }
  fuzz::refusedOrAccepted([&] {
    // history check: the file untouched, an older schema brought forward in memory.
    const HistoryDb db(file, HistoryDb::Open::inspect);
    db.load();
  });
  fuzz::refusedOrAccepted([&] {
    const StoredHistory h = HistoryDb(file, HistoryDb::Open::read_only).load();
    const HistoryAnalysis a = analyseHistory(h, {}, HistoryQuery{});
    changesJson(a, file, HistoryQuery{});
    listJson(h, a, file);
  });
  fuzz::refusedOrAccepted([&] {
    HistoryDb db(file, HistoryDb::Open::existing);
    const StoredHistory h = db.load();
    HistoryQuery q;
    q.include_busy = true;
    q.since = "2026-01-01";
    const HistoryAnalysis a = analyseHistory(h, {}, q);
    changesText(a, file, q, true);
    pageData(a, file, q);
    // history add and merge: the file's runs appended again (each a duplicate, skipped) and one new.
    std::vector<HistoryRun> runs = db.runs();
    if (!runs.empty()) {
      runs.push_back(runs.front());
      runs.back().run_id += "-again";
    }
    db.addRuns(runs);
    // history add of a run whose results.csv said these numbers: filed, or refused whole.
    if (!runs.empty() && !runs.front().points.empty()) {
      HistoryRun r = runs.front();
      r.run_id += "-bounded";
      r.points.front().load_avg = load;
      r.points.front().other_cpu_own = other;
      r.points.front().repetitions = repetitions;
      db.addRuns({r});
    }
  });
  return 0;
}
