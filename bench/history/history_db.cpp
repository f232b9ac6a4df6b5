#include "history/history_db.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "report/machine.hpp"

namespace texbench {
namespace {

// PRAGMA application_id of a texbench history ("txbh"): another program's SQLite file is
// refused by name instead of read as an empty history.
constexpr int kApplicationId = 0x74786268;
constexpr int kBusyTimeoutMs = 15000;

// Schema version N is reached by running step N-1 on version N-1; each step runs in the
// migrating transaction. Never edit a step once released: add one.
constexpr const char* kMigrations[kHistorySchema] = {
    // 1: commits in the order first filed, runs filed under them, stacks, series (one config on
    // one stack) and their points.
    R"sql(
      CREATE TABLE commits(id TEXT PRIMARY KEY, time TEXT NOT NULL, seq INTEGER NOT NULL UNIQUE);
      CREATE TABLE runs(id INTEGER PRIMARY KEY, run_id TEXT NOT NULL UNIQUE,
                        commit_id TEXT NOT NULL REFERENCES commits(id), commit_given INTEGER NOT NULL,
                        date TEXT NOT NULL, host TEXT NOT NULL, source TEXT NOT NULL,
                        texbench_version TEXT NOT NULL, configs INTEGER NOT NULL, added TEXT NOT NULL);
      CREATE TABLE stacks(id INTEGER PRIMARY KEY, key TEXT NOT NULL UNIQUE, label TEXT NOT NULL);
      CREATE TABLE series(id INTEGER PRIMARY KEY, stack INTEGER NOT NULL REFERENCES stacks(id),
                          config TEXT NOT NULL, technique TEXT NOT NULL, UNIQUE(stack, config));
      CREATE TABLE points(run INTEGER NOT NULL REFERENCES runs(id), series INTEGER NOT NULL REFERENCES series(id),
                          median_ms REAL NOT NULL, ci_low_ms REAL NOT NULL, ci_high_ms REAL NOT NULL,
                          frames INTEGER NOT NULL, repetitions INTEGER NOT NULL, load_avg REAL NOT NULL,
                          other_cpu REAL NOT NULL, busy INTEGER NOT NULL, compile_ms REAL NOT NULL,
                          program_bytes INTEGER NOT NULL, technique_hash TEXT NOT NULL,
                          PRIMARY KEY(run, series)) WITHOUT ROWID;
    )sql",
    // 2: why a point costs what it costs (fragments shaded, march steps taken), and points found
    // by series without a scan.
    R"sql(
      ALTER TABLE points ADD COLUMN fragments REAL NOT NULL DEFAULT -1;
      ALTER TABLE points ADD COLUMN steps_linear_mean REAL NOT NULL DEFAULT -1;
      CREATE INDEX points_by_series ON points(series);
    )sql",
    // 3: the load on the CPUs the run used (busy is judged by it where it is known; -1 before).
    R"sql(
      ALTER TABLE points ADD COLUMN other_cpu_own REAL NOT NULL DEFAULT -1;
    )sql",
};

[[noreturn]] void refuse(const std::string& path, sqlite3* db, const std::string& doing) {
  const int code = db ? sqlite3_extended_errcode(db) : SQLITE_ERROR;
  const std::string what = db ? sqlite3_errmsg(db) : "cannot open";
  const int primary = code & 0xff;
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT)
    throw UsageError(path + " is not a texbench history or is damaged (" + what + ", " + doing +
                     "); restore it from a copy, or give another --db");
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED)
    throw UsageError(path + " stayed locked by another writer for " + std::to_string(kBusyTimeoutMs / 1000) +
                     " s (" + doing + "); try again when it is done");
  if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM)
    throw UsageError("cannot " + doing + " " + path + ": " + what + "; check the path and its permissions");
  if (primary == SQLITE_FULL || primary == SQLITE_IOERR)
    throw WriteError("cannot " + doing + " " + path + ": " + what + "; the history is as it was before");
  // Anything else from a file texbench opened is the file's (a table dropped by hand: "no such
  // table"), not the command's.
  throw UsageError(path + " is damaged (" + what + ", " + doing + "); restore it from a copy");
}

// A prepared statement, finalized when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) refuse(path, db, "reading its tables");
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(stmt_); }

  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, long long v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  // true: a row is there to read; false: done.
  bool step(const char* doing = "reading it") {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    refuse(path_, db_, doing);
  }
  void run(const char* doing) {
    step(doing);
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  // Columns, type-checked: SQLite stores whatever it is given, and a hand-edited file may hold
  // text where a number belongs; such a value is refused, not read as 0.
  double real(int i) const {
    const int type = sqlite3_column_type(stmt_, i);
    const double v = sqlite3_column_double(stmt_, i);
    if ((type != SQLITE_FLOAT && type != SQLITE_INTEGER) || !std::isfinite(v)) damaged(i, "a number");
    return v;
  }
  long long integer(int i) const {
    if (sqlite3_column_type(stmt_, i) != SQLITE_INTEGER) damaged(i, "a whole number");
    return sqlite3_column_int64(stmt_, i);
  }
  std::string text(int i) const {
    if (sqlite3_column_type(stmt_, i) != SQLITE_TEXT) damaged(i, "text");
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
    return std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)));
  }

 private:
  [[noreturn]] void damaged(int i, const char* kind) const {
    throw UsageError(path_ + " is damaged: column " + sqlite3_column_name(stmt_, i) + " holds " +
                     (sqlite3_column_type(stmt_, i) == SQLITE_NULL ? "NULL" : "a value") + " where " + kind +
                     " belongs; restore it from a copy");
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* stmt_ = nullptr;
};

// Every column of every table as texbench writes it, checked in SQL on every open (one scan a
// table): SQLite keeps whatever a hand edit puts in, and a reader that took text for a number, a
// 7 for a flag or 'garbage' for a date would judge, draw or append on top of it (issue 42). The
// C++ readers check the types again as they read; this is the check of the values.
struct ColumnRule {
  std::string column;
  std::string valid;  // an SQL expression of the column, true when the value is one texbench writes
  std::string what;   // what belongs there, for the message
};
struct TableRules {
  std::string table;
  std::string row;  // an SQL expression naming the row in the message
  std::vector<ColumnRule> columns;
};

// SQL tests of one column: a finite number (SQLite reads 1e999 as infinity), a whole number in
// a range, text, a name, a flag, an ISO 8601 time (git's %cI, texbench's UTC), -1 for "unknown".
std::string isNumber(const std::string& c) { return "(typeof(" + c + ") IN ('integer', 'real') AND abs(" + c + ") < 1e999)"; }
std::string isCount(const std::string& c, long long min, long long max) {
  return "(typeof(" + c + ") = 'integer' AND " + c + " BETWEEN " + std::to_string(min) + " AND " + std::to_string(max) + ")";
}
std::string isText(const std::string& c) { return "(typeof(" + c + ") = 'text')"; }
std::string isName(const std::string& c) { return "(" + isText(c) + " AND length(" + c + ") > 0)"; }
std::string isFlag(const std::string& c) { return "(typeof(" + c + ") = 'integer' AND " + c + " IN (0, 1))"; }
std::string isTime(const std::string& c) {
  return "(" + isText(c) + " AND " + c + " GLOB '[0-9][0-9][0-9][0-9]-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-6][0-9]*'" +
         " AND julianday(" + c + ") IS NOT NULL)";
}
std::string isTimeOrEmpty(const std::string& c) { return "(" + isText(c) + " AND (" + c + " = '' OR " + isTime(c) + "))"; }
// -1 (unknown), or from 0 to `max` (an SQL expression).
std::string isUnknownOrUpTo(const std::string& c, const std::string& max) {
  return "(" + isNumber(c) + " AND (" + c + " = -1 OR (" + c + " >= 0 AND " + c + " <= " + max + ")))";
}
// A time in ms: above 0 and at most an hour, as every run reader takes a frame time (CsvRow::frameTime).
std::string isFrameTime(const std::string& c) { return "(" + isNumber(c) + " AND " + c + " > 0 AND " + c + " <= 3.6e6)"; }

// The bounds, each what the value can be (issue 47: other_cpu_own 1e308 was read as a load and
// judged). Counts: 2^53, exact in a double and in the JSON and page that carry them; ints: what
// the reader's int holds. A load average counts runnable tasks, at most Linux's PID_MAX_LIMIT.
constexpr long long kCountMax = 9007199254740992LL;
constexpr long long kIntMax = 2147483647LL;
constexpr const char* kLoadMax = "4194304";
constexpr const char* kMsMax = "3.6e6";
// The cores meta.json may say (report/meta_check.cpp): the fallback where a stack records none.
constexpr long long kCoresMax = 1 << 20;
// Other processes' load, in cores, at most twice the cores of the machine the point's stack
// records: they cannot take more than the machine has, and the factor leaves /proc/stat's
// rounding to a whole tick per CPU at each end of an interval as short as one tick. Looked up
// only above 2 (twice one core), so the scan reads the stack for no ordinary point.
std::string isOtherLoad(const std::string& c) {
  const std::string cores =
      "(SELECT CASE WHEN json_valid(st.key) AND json_type(st.key, '$.cores') = 'integer' AND "
      "json_extract(st.key, '$.cores') BETWEEN 1 AND " + std::to_string(kCoresMax) +
      " THEN json_extract(st.key, '$.cores') ELSE " + std::to_string(kCoresMax) +
      " END FROM series s JOIN stacks st ON st.id = s.stack WHERE s.id = points.series)";
  return "(" + isNumber(c) + " AND (" + c + " = -1 OR (" + c + " >= 0 AND (" + c + " <= 2 OR " + c +
         " <= 2 * coalesce(" + cores + ", " + std::to_string(kCoresMax) + ")))))";
}

const std::vector<TableRules>& historyRules() {
  const std::string count = "a whole number 0 to 2^53";
  static const std::vector<TableRules> rules = {
      {"commits", "'commit ' || id",
       {{"id", isName("id"), "a commit name"},
        {"time", isTimeOrEmpty("time"), "an ISO 8601 time or ''"},
        {"seq", isCount("seq", 1, kCountMax), "a whole number 1 to 2^53"}}},
      {"runs", "'run ' || run_id",
       {{"run_id", isName("run_id"), "a run id"},
        {"commit_id", isName("commit_id"), "a commit name"},
        {"commit_given", isFlag("commit_given"), "0 or 1"},
        {"date", isTimeOrEmpty("date"), "an ISO 8601 time or ''"},
        {"host", isText("host"), "text"},
        {"source", isText("source"), "text"},
        {"texbench_version", isText("texbench_version"), "text"},
        {"configs", isCount("configs", 0, kIntMax), "a whole number 0 to 2^31-1"},
        {"added", isTime("added"), "an ISO 8601 time"}}},
      // The key's cores bound every point's load (isOtherLoad): a whole number or none.
      {"stacks", "'stack ' || id",
       {{"key", "(" + isText("key") + " AND CASE WHEN json_valid(key) THEN json_type(key) = 'object' ELSE 0 END)", "a JSON object"},
        {"key", "CASE WHEN json_valid(key) THEN coalesce(json_type(key, '$.cores'), 'null') = 'null' OR "
                "(json_type(key, '$.cores') = 'integer' AND json_extract(key, '$.cores') BETWEEN 0 AND " +
                std::to_string(kCoresMax) + ") ELSE 0 END",
         "a JSON object whose cores is a whole number 0 to 2^20, or null"},
        {"label", isText("label"), "text"}}},
      {"series", "'series ' || id",
       {{"stack", isCount("stack", 1, kCountMax), "a stack's id"},
        {"config", isName("config"), "a config name"},
        {"technique", isName("technique"), "a technique name"}}},
      // Named by the config and the run's id (what `history list` shows), looked up only for the
      // row refused.
      {"points",
       "'config ' || coalesce((SELECT config FROM series WHERE id = points.series), 'of series ' || points.series) || "
       "' of run ' || coalesce((SELECT run_id FROM runs WHERE id = points.run), points.run)",
       {{"run", isCount("run", 1, kCountMax), "a run's id"},
        {"series", isCount("series", 1, kCountMax), "a series' id"},
        {"median_ms", isFrameTime("median_ms"), "a time in ms above 0 and at most 3.6e6 (an hour)"},
        {"ci_low_ms", "(" + isFrameTime("ci_low_ms") + " AND ci_low_ms <= median_ms)",
         "a time above 0 and at most the median"},
        {"ci_high_ms", "(" + isFrameTime("ci_high_ms") + " AND ci_high_ms >= median_ms)",
         "a time at least the median and at most 3.6e6 ms"},
        {"frames", isCount("frames", 0, kCountMax), count},
        {"repetitions", isCount("repetitions", 1, kIntMax), "a whole number 1 to 2^31-1"},
        {"load_avg", isUnknownOrUpTo("load_avg", kLoadMax), "a load 0 to 4194304, or -1"},
        {"other_cpu", isOtherLoad("other_cpu"), "a load of -1 (unknown) or 0 to twice its stack's cores"},
        {"busy", isFlag("busy"), "0 or 1"},
        {"compile_ms", isUnknownOrUpTo("compile_ms", kMsMax), "a time 0 to 3.6e6 ms, or -1"},
        {"program_bytes", isCount("program_bytes", -1, kCountMax), "a size 0 to 2^53, or -1"},
        {"technique_hash", isText("technique_hash"), "text"},
        {"fragments", "(" + isUnknownOrUpTo("fragments", std::to_string(kCountMax)) + " AND fragments = round(fragments))",
         "a whole count 0 to 2^53, or -1"},
        {"steps_linear_mean", isUnknownOrUpTo("steps_linear_mean", std::to_string(kIntMax)),
         "a mean 0 to 2^31-1, or -1"},
        {"other_cpu_own", isOtherLoad("other_cpu_own"), "a load of -1 (unknown) or 0 to twice its stack's cores"}}},
  };
  return rules;
}

// A point's median and interval as texbench writes them: above 0, the median inside.
void checkPoint(const std::string& path, double median_ms, double low_ms, double high_ms) {
  if (!(median_ms > 0 && low_ms > 0 && low_ms <= median_ms && high_ms >= median_ms))
    throw UsageError(path + " is damaged: a point has median " + numberText(median_ms) + " ms and interval [" +
                     numberText(low_ms) + ", " + numberText(high_ms) + "]; restore it from a copy");
}

void exec(sqlite3* db, const std::string& path, const char* sql, const char* doing) {
  if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) refuse(path, db, doing);
}

long long pragma(sqlite3* db, const std::string& path, const char* sql) {
  Statement s(db, path, sql);
  if (!s.step("reading its header")) return 0;
  return s.integer(0);
}

// One transaction, rolled back unless committed: an error (or an exception) half-way leaves the
// file as it was. A process killed half-way leaves it so too: SQLite's journal undoes it at the
// next open.
class Transaction {
 public:
  // write: IMMEDIATE takes the write lock at once, so two writers queue on the busy timeout
  // instead of both reading and then one failing to upgrade. read: a snapshot, so a writer
  // appending meanwhile is seen whole or not at all.
  enum class Kind { write, read };
  Transaction(sqlite3* db, const std::string& path, Kind kind = Kind::write) : db_(db), path_(path) {
    exec(db, path, kind == Kind::write ? "BEGIN IMMEDIATE" : "BEGIN",
         kind == Kind::write ? "starting to write" : "read");
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    exec(db_, path_, "COMMIT", "writing");
    done_ = true;
  }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }

 private:
  sqlite3* db_;
  std::string path_;
  bool done_ = false;
};

// What SQLite may open: a regular file, or a new name in a directory there is. An empty name is
// SQLite's temporary database, deleted on close (a history that keeps nothing); a device or a
// FIFO is opened as a file and its journal written beside it (/dev/null-journal).
void requireHistoryPath(const std::string& path, HistoryDb::Open mode) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError("--db is empty; give a history file, e.g. reports/history.sqlite");
  std::error_code ec;
  const fs::file_status own = fs::symlink_status(path, ec);
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st)) {
    if (fs::is_directory(st)) throw UsageError("--db " + path + " is a directory; give a file, e.g. " + path + "/history.sqlite");
    if (!fs::is_regular_file(st))
      throw UsageError(path + " is a " + std::string(fileKind(st.type())) +
                       ", not a history file; give a regular file or a new name");
    return;
  }
  if (fs::is_symlink(own))
    throw UsageError(path + " is a symbolic link to nothing; give the history file itself or a new name");
  if (mode != HistoryDb::Open::create)
    throw UsageError("no history at " + path + "; `texbench history add RUN --db " + path + "` makes one");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError("no directory " + parent.string() + " to make the history " + path + " in; create it first");
}

// A value texbench would not have written: where it is and what belongs there.
struct BadValue {
  std::string table, column, row, value, what;
};

// The first value of any table that texbench would not have written, named with its row, or
// none: one query a table, the columns tested in order. Inside the caller's transaction.
std::optional<BadValue> firstBadValue(sqlite3* db, const std::string& path) {
  for (const TableRules& table : historyRules()) {
    // The first rule broken in the first row off (by its index: a column may have several), and
    // its value, in one scan.
    std::string which = "CASE", value = "CASE", any;
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      const ColumnRule& c = table.columns[i];
      const std::string bad = "NOT coalesce(" + c.valid + ", 0)";
      which += " WHEN " + bad + " THEN " + std::to_string(i);
      value += " WHEN " + bad + " THEN coalesce(CAST(" + c.column + " AS TEXT), 'NULL')";
      any += (any.empty() ? "" : " OR ") + bad;
    }
    const std::string sql = "SELECT " + which + " END, " + value + " END, coalesce(" + table.row + ", '?') FROM " +
                            table.table + " WHERE " + any + " LIMIT 1";
    Statement s(db, path, sql.c_str());
    if (!s.step("checking its tables")) continue;
    const ColumnRule& rule = table.columns.at(static_cast<std::size_t>(s.integer(0)));
    return BadValue{table.table, rule.column, s.text(2).substr(0, 80), s.text(1), rule.what};
  }
  return std::nullopt;
}

void checkTables(sqlite3* db, const std::string& path) {
  Transaction t(db, path, Transaction::Kind::read);
  if (const std::optional<BadValue> bad = firstBadValue(db, path))
    throw UsageError(path + " is damaged: " + bad->table + "." + bad->column + " of " + bad->row + " holds " +
                     quoteValue(bad->value, 40) + " where " + bad->what + " belongs; restore it from a copy");
  // Every reference to a row that is there: a point of a run or series the file does not hold,
  // a run of a commit it does not list, a series of a stack it lacks (hand deletes, hand edits).
  {
    Statement s(db, path, "PRAGMA foreign_key_check");
    if (s.step("checking its tables")) {
      const std::string table = s.text(0), parent = s.text(2);
      throw UsageError(path + " is damaged: a row of " + table + " refers to a row of " + parent +
                       " that is not there; restore it from a copy");
    }
  }
  t.commit();
}

}  // namespace

void HistoryDb::Closer::operator()(sqlite3* db) const { sqlite3_close_v2(db); }

// The file copied whole into a database in memory, the file opened read-only: what `inspect`
// checks and brings forward in place of the file, which it never writes.
sqlite3* copyIntoMemory(const std::string& path) {
  sqlite3* file = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &file, SQLITE_OPEN_READONLY, nullptr);
  const std::unique_ptr<sqlite3, int (*)(sqlite3*)> owned(file, sqlite3_close_v2);
  if (rc != SQLITE_OK) refuse(path, file, "open");
  sqlite3_extended_result_codes(file, 1);
  sqlite3_busy_timeout(file, kBusyTimeoutMs);
  sqlite3* memory = nullptr;
  if (sqlite3_open_v2(":memory:", &memory, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    sqlite3_close_v2(memory);
    throw WriteError("cannot open a database in memory to check " + path + " in");
  }
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> copy(memory, sqlite3_close_v2);
  sqlite3_extended_result_codes(memory, 1);
  sqlite3_backup* backup = sqlite3_backup_init(memory, "main", file, "main");
  if (!backup) refuse(path, memory, "read");
  int step = SQLITE_OK;
  // A writer's lock is waited on as every open waits (the busy timeout), in short naps.
  for (int waited_ms = 0; (step = sqlite3_backup_step(backup, -1)) == SQLITE_BUSY || step == SQLITE_LOCKED;) {
    if (waited_ms >= kBusyTimeoutMs) break;
    sqlite3_sleep(50);
    waited_ms += 50;
  }
  // finish sets the step's error on the copy's connection, where refuse reads it.
  sqlite3_backup_finish(backup);
  if (step != SQLITE_DONE) refuse(path, memory, "read");
  return copy.release();
}

HistoryDb::HistoryDb(const std::string& path, Open mode) : path_(path) {
  requireHistoryPath(path, mode);
  const int flags = (mode == Open::read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) |
                    (mode == Open::create ? SQLITE_OPEN_CREATE : 0);
  sqlite3* raw = nullptr;
  if (mode == Open::inspect) {
    raw = copyIntoMemory(path);
    db_.reset(raw);
  } else {
    const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
    db_.reset(raw);
    if (rc != SQLITE_OK) refuse(path, raw, "open");
  }
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);

  // The header's three figures from one snapshot: read apart, a second `history add` creating the
  // same new file could see its user_version still 0 and then its tables, and call it damaged
  // (seen under the sanitizers' load: two adds at once, one refused with exit 2).
  long long app = 0, version = 0, tables = 0;
  {
    Transaction header(raw, path, Transaction::Kind::read);
    app = pragma(raw, path, "PRAGMA application_id");
    version = pragma(raw, path, "PRAGMA user_version");
    tables = pragma(raw, path, "SELECT count(*) FROM sqlite_master");
  }
  if (app != kApplicationId && !(app == 0 && version == 0 && tables == 0))
    throw UsageError(path + " is an SQLite database but not a texbench history (application_id " + std::to_string(app) +
                     "); give another --db");
  // user_version is a signed 32-bit field: below 0 no texbench wrote it; 0 is an empty file's.
  if (version < 0) throw UsageError(path + " is damaged: its schema number is " + std::to_string(version) + "; restore it from a copy");
  if (version == 0 && tables > 0)
    throw UsageError(path + " is damaged: it holds tables but no schema number; restore it from a copy");
  schema_as_opened_ = static_cast<int>(version);
  if (version > kHistorySchema)
    throw UsageError(path + " is a history of schema " + std::to_string(version) + "; this texbench reads schema " +
                     std::to_string(kHistorySchema) + " and older: use a newer texbench");
  if (version < kHistorySchema) {
    if (mode == Open::read_only)
      throw UsageError(path + " is a history of schema " + std::to_string(version) + ", older than this texbench's " +
                       std::to_string(kHistorySchema) + ": `texbench history list --db " + path + "` brings it forward");
    // WAL before the first table: readers then never wait on a writer, and two appends queue.
    exec(raw, path, "PRAGMA journal_mode=WAL", "set up");
    Transaction t(raw, path);
    version = pragma(raw, path, "PRAGMA user_version");  // another process may have migrated it meanwhile
    if (version < 0 || version > kHistorySchema)
      throw UsageError(path + " changed schema to " + std::to_string(version) + " while it was opened; open it again");
    for (long long v = version; v < kHistorySchema; ++v) exec(raw, path, kMigrations[v], "migrate");
    const std::string stamp = "PRAGMA user_version=" + std::to_string(kHistorySchema) +
                              "; PRAGMA application_id=" + std::to_string(kApplicationId);
    exec(raw, path, stamp.c_str(), "migrate");
    t.commit();
  }
  exec(raw, path, "PRAGMA foreign_keys=ON", "open");
  checkTables(raw, path);
}

HistoryDb::HistoryDb(HistoryDb&&) noexcept = default;
HistoryDb& HistoryDb::operator=(HistoryDb&&) noexcept = default;
HistoryDb::~HistoryDb() = default;

int HistoryDb::schema() const { return static_cast<int>(pragma(db_.get(), path_, "PRAGMA user_version")); }

AddOutcome HistoryDb::addRuns(const std::vector<HistoryRun>& runs) {
  sqlite3* db = db_.get();
  AddOutcome out;
  Transaction t(db, path_);
  Statement find_run(db, path_, "SELECT 1 FROM runs WHERE run_id = ?");
  Statement find_commit(db, path_, "SELECT time FROM commits WHERE id = ?");
  Statement add_commit(db, path_,
                       "INSERT INTO commits(id, time, seq) VALUES (?, ?, (SELECT coalesce(max(seq), 0) + 1 FROM commits))");
  Statement date_commit(db, path_, "UPDATE commits SET time = ? WHERE id = ?");
  Statement add_stack(db, path_, "INSERT OR IGNORE INTO stacks(key, label) VALUES (?, ?)");
  Statement find_stack(db, path_, "SELECT id FROM stacks WHERE key = ?");
  Statement add_run(db, path_,
                    "INSERT INTO runs(run_id, commit_id, commit_given, date, host, source, texbench_version, configs, added) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Statement add_series(db, path_, "INSERT OR IGNORE INTO series(stack, config, technique) VALUES (?, ?, ?)");
  Statement find_series(db, path_, "SELECT id FROM series WHERE stack = ? AND config = ?");
  Statement add_point(db, path_,
                      "INSERT INTO points(run, series, median_ms, ci_low_ms, ci_high_ms, frames, repetitions, load_avg, "
                      "other_cpu, busy, compile_ms, program_bytes, technique_hash, fragments, steps_linear_mean, "
                      "other_cpu_own) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  const std::string added = utcNowIso();
  for (const HistoryRun& run : runs) {
    find_run.bind(1, run.run_id);
    const bool known = find_run.step();
    find_run.reset();
    if (known) {
      out.duplicates.push_back(run.run_id);
      continue;
    }
    find_commit.bind(1, run.commit);
    if (!find_commit.step()) {
      find_commit.reset();
      add_commit.bind(1, run.commit).bind(2, run.commit_time).run("writing");
    } else {
      const bool undated = find_commit.text(0).empty();
      find_commit.reset();
      if (undated && !run.commit_time.empty()) date_commit.bind(1, run.commit_time).bind(2, run.commit).run("writing");
    }
    add_stack.bind(1, run.stack.key).bind(2, run.stack.label).run("writing");
    find_stack.bind(1, run.stack.key);
    find_stack.step();
    const long long stack = find_stack.integer(0);
    find_stack.reset();
    add_run.bind(1, run.run_id).bind(2, run.commit).bind(3, static_cast<long long>(run.commit_given))
        .bind(4, run.date).bind(5, run.host).bind(6, run.source).bind(7, run.texbench_version)
        .bind(8, static_cast<long long>(run.configs)).bind(9, added).run("writing");
    const long long run_row = sqlite3_last_insert_rowid(db);
    for (const HistoryPoint& p : run.points) {
      add_series.bind(1, stack).bind(2, p.config).bind(3, p.technique).run("writing");
      find_series.bind(1, stack).bind(2, p.config);
      find_series.step();
      const long long series = find_series.integer(0);
      find_series.reset();
      add_point.bind(1, run_row).bind(2, series).bind(3, p.median_ms).bind(4, p.ci_low_ms).bind(5, p.ci_high_ms)
          .bind(6, p.frames).bind(7, static_cast<long long>(p.repetitions)).bind(8, p.load_avg).bind(9, p.other_cpu)
          .bind(10, static_cast<long long>(p.busy)).bind(11, p.compile_ms).bind(12, p.program_bytes)
          .bind(13, p.technique_hash).bind(14, p.fragments).bind(15, p.steps_linear_mean)
          .bind(16, p.other_cpu_own).run("writing");
      ++out.points;
    }
    ++out.added;
  }
  // What was just written held to the rules every open holds the file to (the file was whole
  // when opened, so a value off is one of these runs'): a run whose results.csv says a load of
  // 1e308 is refused here, not filed to make the history unreadable.
  if (const std::optional<BadValue> bad = firstBadValue(db, path_))
    throw UsageError("cannot file " + bad->row + " in " + path_ + ": " + bad->table + "." + bad->column + " would hold " +
                     quoteValue(bad->value, 40) + " where " + bad->what + " belongs; nothing was filed");
  t.commit();
  return out;
}

StoredHistory HistoryDb::load() const {
  sqlite3* db = db_.get();
  StoredHistory h;
  Transaction t(db, path_, Transaction::Kind::read);
  {
    Statement commits(db, path_, "SELECT id, time, seq FROM commits ORDER BY seq");
    while (commits.step()) h.commits.push_back({commits.text(0), commits.text(1), commits.integer(2)});
    Statement stacks(db, path_, "SELECT id, key, label FROM stacks ORDER BY id");
    while (stacks.step()) h.stacks.push_back({stacks.integer(0), stacks.text(1), stacks.text(2)});
    Statement series(db, path_, "SELECT id, stack, config, technique FROM series ORDER BY id");
    while (series.step()) h.series.push_back({series.integer(0), series.integer(1), series.text(2), series.text(3)});
    Statement runs(db, path_, "SELECT id, run_id, commit_id, date, host, source, commit_given FROM runs ORDER BY id");
    while (runs.step())
      h.runs.push_back({runs.integer(0), runs.text(1), runs.text(2), runs.text(3), runs.text(4), runs.text(5),
                        runs.integer(6) != 0});
    Statement points(db, path_,
                     "SELECT p.series, p.run, r.commit_id, p.median_ms, p.ci_low_ms, p.ci_high_ms, p.frames, "
                     "p.repetitions, p.load_avg, p.other_cpu, p.busy, p.technique_hash "
                     "FROM points p JOIN runs r ON r.id = p.run ORDER BY p.run, p.series");
    while (points.step()) {
      StoredPoint p{points.integer(0), points.integer(1), points.text(2), points.real(3), points.real(4),
                    points.real(5), points.integer(6), static_cast<int>(points.integer(7)), points.real(8),
                    points.real(9), points.integer(10) != 0, points.text(11)};
      checkPoint(path_, p.median_ms, p.ci_low_ms, p.ci_high_ms);
      h.points.push_back(std::move(p));
    }
  }
  t.commit();
  return h;
}

std::vector<HistoryRun> HistoryDb::runs() const {
  sqlite3* db = db_.get();
  std::vector<HistoryRun> out;
  std::map<long long, std::size_t> by_row;
  Transaction t(db, path_, Transaction::Kind::read);
  {
    Statement runs(db, path_,
                   "SELECT r.id, r.run_id, r.commit_id, r.commit_given, c.time, r.date, r.host, r.source, "
                   "r.texbench_version, r.configs FROM runs r JOIN commits c ON c.id = r.commit_id ORDER BY r.id");
    while (runs.step()) {
      HistoryRun r;
      r.run_id = runs.text(1);
      r.commit = runs.text(2);
      r.commit_given = runs.integer(3) != 0;
      r.commit_time = runs.text(4);
      r.date = runs.text(5);
      r.host = runs.text(6);
      r.source = runs.text(7);
      r.texbench_version = runs.text(8);
      r.configs = static_cast<int>(runs.integer(9));
      by_row[runs.integer(0)] = out.size();
      out.push_back(std::move(r));
    }
    Statement points(db, path_,
                     "SELECT p.run, st.key, st.label, s.config, s.technique, p.median_ms, p.ci_low_ms, p.ci_high_ms, "
                     "p.frames, p.repetitions, p.load_avg, p.other_cpu, p.busy, p.compile_ms, p.program_bytes, "
                     "p.technique_hash, p.fragments, p.steps_linear_mean, p.other_cpu_own "
                     "FROM points p JOIN series s ON s.id = p.series JOIN stacks st ON st.id = s.stack "
                     "ORDER BY p.run, p.series");
    while (points.step()) {
      const auto row = by_row.find(points.integer(0));
      if (row == by_row.end())
        throw UsageError(path_ + " is damaged: a point of a run it does not list; restore it from a copy");
      HistoryRun& r = out[row->second];
      r.stack = {points.text(1), points.text(2)};
      HistoryPoint p;
      p.config = points.text(3);
      p.technique = points.text(4);
      p.median_ms = points.real(5);
      p.ci_low_ms = points.real(6);
      p.ci_high_ms = points.real(7);
      checkPoint(path_, p.median_ms, p.ci_low_ms, p.ci_high_ms);  // a merge must not carry damage on
      p.frames = points.integer(8);
      p.repetitions = static_cast<int>(points.integer(9));
      p.load_avg = points.real(10);
      p.other_cpu = points.real(11);
      p.busy = points.integer(12) != 0;
      p.compile_ms = points.real(13);
      p.program_bytes = points.integer(14);
      p.technique_hash = points.text(15);
      p.fragments = points.real(16);
      p.steps_linear_mean = points.real(17);
      p.other_cpu_own = points.real(18);
      r.points.push_back(std::move(p));
    }
  }
  t.commit();
  return out;
}

}  // namespace texbench
