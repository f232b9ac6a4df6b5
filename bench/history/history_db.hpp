#pragma once
// A history of frame times in one SQLite file (default reports/history.sqlite): runs filed under
// commits, their points grouped into series (one config on one stack). A versioned schema
// (PRAGMA user_version) migrated forward on open, WAL and a busy timeout so that two CI jobs can
// append at once, and every append one transaction: a writer killed half-way leaves the file as
// it was. SQLite objects are owned by move-only handles; errors are UsageError naming the file.
#include <memory>
#include <string>
#include <vector>

#include "history/history_record.hpp"

struct sqlite3;

namespace texbench {

inline constexpr int kHistorySchema = 3;

// What a read of the whole history gives: plain rows, for the analysis and the page.
struct StoredCommit {
  std::string id, time;
  long long seq = 0;  // the order commits were first added in
};
struct StoredStack {
  long long id = 0;
  std::string key, label;
};
struct StoredSeries {
  long long id = 0, stack = 0;
  std::string config, technique;
};
struct StoredPoint {
  long long series = 0, run = 0;
  std::string commit;
  double median_ms = 0, ci_low_ms = 0, ci_high_ms = 0;
  long long frames = 0;
  int repetitions = 1;
  double load_avg = -1, other_cpu = -1;
  bool busy = false;
  std::string technique_hash;
};
struct StoredRun {
  long long id = 0;
  std::string run_id, commit, date, host, source;
  bool commit_given = false;
};
struct StoredHistory {
  std::vector<StoredCommit> commits;  // by seq
  std::vector<StoredStack> stacks;
  std::vector<StoredSeries> series;
  std::vector<StoredRun> runs;        // in the order added
  std::vector<StoredPoint> points;
};

struct AddOutcome {
  int added = 0;            // runs filed
  std::vector<std::string> duplicates;  // run ids already there, left alone
  long long points = 0;
};

class HistoryDb {
 public:
  enum class Open { create, existing, read_only, inspect };
  // create: a new file if there is none (its directory must exist); existing: refused when
  // there is no file; read_only: not written, so not migrated (a file of an older schema is
  // refused: open it once for writing); inspect: the file read once into memory and everything
  // else done there (an older schema brought forward, checked whole), so it is never written
  // (`history check`, the gate's look before it builds). Refused, naming the file: not an SQLite
  // file or a damaged one, another application's database, a schema newer than this texbench
  // reads, a value texbench would not have written (every column of every table is bounded by
  // what it can be).
  HistoryDb(const std::string& path, Open mode);
  HistoryDb(HistoryDb&&) noexcept;
  HistoryDb& operator=(HistoryDb&&) noexcept;
  ~HistoryDb();

  // Files the runs in one transaction (all or none); a run whose run_id is there is skipped.
  AddOutcome addRuns(const std::vector<HistoryRun>& runs);
  StoredHistory load() const;
  // The runs as addRuns takes them (history merge reads its sources through this).
  std::vector<HistoryRun> runs() const;
  int schema() const;
  // The schema the file was at when opened (before any migration; 0: an empty file).
  int schemaAsOpened() const { return schema_as_opened_; }
  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(sqlite3* db) const;
  };
  std::string path_;
  std::unique_ptr<sqlite3, Closer> db_;
  int schema_as_opened_ = 0;
};

}  // namespace texbench
