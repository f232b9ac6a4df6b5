#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "history/history_changes.hpp"
#include "history/history_db.hpp"
#include "support/raw_sql.hpp"
#include "support/scratch_dir.hpp"
#include "support/usage_error.hpp"

#include <map>

namespace texbench::testing {
namespace {

HistoryRun run(const std::string& id, const std::string& commit, double ms, const std::string& stack = "k") {
  HistoryRun r;
  r.run_id = id;
  r.commit = commit;
  r.commit_time = "2026-12-0" + commit.substr(commit.size() - 1) + "T10:00:00Z";
  r.date = "2026-12-17T10:00:00Z";
  r.host = "vm";
  r.source = "/runs/" + id;
  r.texbench_version = "0.1.0";
  r.stack = {"{\"renderer\":\"" + stack + "\"}", "stack " + stack};  // a key as historyStackOf writes one: JSON
  r.configs = 2;
  for (const char* config : {"pom:form=const", "phong:view=45"}) {
    HistoryPoint p;
    p.config = config;
    p.technique = std::string(config).substr(0, std::string(config).find(':'));
    p.median_ms = ms;
    p.ci_low_ms = ms * 0.99;
    p.ci_high_ms = ms * 1.01;
    p.frames = 100;
    r.points.push_back(p);
  }
  return r;
}

// Raw SQL on a history file, as another program (or a hand) would.
void sql(const std::string& path, const std::string& text) { texbench::testing::rawSql(path, text); }

void expectRefusal(const std::function<void()>& f, const std::string& part) {
  const std::string message = usageError(f);
  EXPECT_NE(message.find(part), std::string::npos) << "refused with: '" << message << "', expected '" << part << "'";
}

class HistoryDbTest : public ScratchDir {};

}  // namespace

TEST_F(HistoryDbTest, RunsComeBackAsFiledAndADuplicateIsLeftAlone) {
  HistoryDb db(path("h.sqlite"), HistoryDb::Open::create);
  EXPECT_EQ(db.schema(), kHistorySchema);
  const AddOutcome first = db.addRuns({run("a", "c1", 1.0), run("b", "c2", 1.1)});
  EXPECT_EQ(first.added, 2);
  EXPECT_EQ(first.points, 4);
  const AddOutcome again = db.addRuns({run("b", "c2", 1.1), run("c", "c3", 1.2)});
  EXPECT_EQ(again.added, 1);
  ASSERT_EQ(again.duplicates.size(), 1u);
  EXPECT_EQ(again.duplicates[0], "b");
  const StoredHistory h = db.load();
  ASSERT_EQ(h.commits.size(), 3u);
  EXPECT_EQ(h.commits[0].id, "c1");
  EXPECT_EQ(h.commits[2].seq, 3);
  EXPECT_EQ(h.series.size(), 2u);
  EXPECT_EQ(h.stacks.size(), 1u);
  EXPECT_EQ(h.points.size(), 6u);
  const std::vector<HistoryRun> back = db.runs();
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].run_id, "b");
  EXPECT_EQ(back[1].stack.key, "{\"renderer\":\"k\"}");
  ASSERT_EQ(back[1].points.size(), 2u);
  EXPECT_DOUBLE_EQ(back[1].points[0].median_ms, 1.1);
}

TEST_F(HistoryDbTest, SeriesOfTwoStacksNeverMix) {
  HistoryDb db(path("h.sqlite"), HistoryDb::Open::create);
  db.addRuns({run("a", "c1", 1.0, "llvmpipe"), run("b", "c1", 5.0, "softpipe")});
  const StoredHistory h = db.load();
  EXPECT_EQ(h.stacks.size(), 2u);
  EXPECT_EQ(h.series.size(), 4u);  // two configs on each stack
}

TEST_F(HistoryDbTest, AFailedAppendLeavesTheFileAsItWas) {
  HistoryDb db(path("h.sqlite"), HistoryDb::Open::create);
  db.addRuns({run("a", "c1", 1.0)});
  // The second run's point breaks a NOT NULL-free rule SQLite enforces: a series row of a
  // config twice in one run (the points' primary key), after the first run of the call went in.
  HistoryRun bad = run("c", "c3", 1.0);
  bad.points.push_back(bad.points.front());
  EXPECT_ANY_THROW(db.addRuns({run("b", "c2", 1.0), bad}));
  const StoredHistory h = db.load();
  EXPECT_EQ(h.runs.size(), 1u);
  EXPECT_EQ(h.commits.size(), 1u);
  EXPECT_EQ(h.points.size(), 2u);
}

TEST_F(HistoryDbTest, AnOlderSchemaIsBroughtForwardWithItsRows) {
  // A file as texbench wrote it at schema 1.
  const std::string file = path("old.sqlite");
  sql(file,
      "CREATE TABLE commits(id TEXT PRIMARY KEY, time TEXT NOT NULL, seq INTEGER NOT NULL UNIQUE);"
      "CREATE TABLE runs(id INTEGER PRIMARY KEY, run_id TEXT NOT NULL UNIQUE, commit_id TEXT NOT NULL REFERENCES commits(id),"
      " commit_given INTEGER NOT NULL, date TEXT NOT NULL, host TEXT NOT NULL, source TEXT NOT NULL,"
      " texbench_version TEXT NOT NULL, configs INTEGER NOT NULL, added TEXT NOT NULL);"
      "CREATE TABLE stacks(id INTEGER PRIMARY KEY, key TEXT NOT NULL UNIQUE, label TEXT NOT NULL);"
      "CREATE TABLE series(id INTEGER PRIMARY KEY, stack INTEGER NOT NULL REFERENCES stacks(id), config TEXT NOT NULL,"
      " technique TEXT NOT NULL, UNIQUE(stack, config));"
      "CREATE TABLE points(run INTEGER NOT NULL REFERENCES runs(id), series INTEGER NOT NULL REFERENCES series(id),"
      " median_ms REAL NOT NULL, ci_low_ms REAL NOT NULL, ci_high_ms REAL NOT NULL, frames INTEGER NOT NULL,"
      " repetitions INTEGER NOT NULL, load_avg REAL NOT NULL, other_cpu REAL NOT NULL, busy INTEGER NOT NULL,"
      " compile_ms REAL NOT NULL, program_bytes INTEGER NOT NULL, technique_hash TEXT NOT NULL,"
      " PRIMARY KEY(run, series)) WITHOUT ROWID;"
      "INSERT INTO commits VALUES('c1', '2026-12-01T10:00:00Z', 1);"
      "INSERT INTO runs VALUES(1, 'old-run', 'c1', 0, '2026-12-01T10:00:00Z', 'vm', '/r', '0.1.0', 1, '2026-12-01T11:00:00Z');"
      "INSERT INTO stacks VALUES(1, '{\"renderer\":\"k\"}', 'stack k');"
      "INSERT INTO series VALUES(1, 1, 'pom:form=const', 'pom');"
      "INSERT INTO points VALUES(1, 1, 2.0, 1.9, 2.1, 50, 1, 0.5, 0.1, 0, 3.0, 100, '');"
      "PRAGMA user_version=1; PRAGMA application_id=1954046568;");
  expectRefusal([&] { HistoryDb(file, HistoryDb::Open::read_only); }, "schema 1, older");
  HistoryDb db(file, HistoryDb::Open::existing);
  EXPECT_EQ(db.schema(), kHistorySchema);  // 1 -> 2 -> 3
  const std::vector<HistoryRun> runs = db.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].run_id, "old-run");
  EXPECT_DOUBLE_EQ(runs[0].points.at(0).median_ms, 2.0);
  EXPECT_DOUBLE_EQ(runs[0].points.at(0).fragments, -1);  // schema 2's column, unknown for old rows
  EXPECT_DOUBLE_EQ(runs[0].points.at(0).other_cpu_own, -1);  // schema 3's, likewise
  db.addRuns({run("new", "c2", 2.0)});
  EXPECT_EQ(db.load().points.size(), 3u);
}

TEST_F(HistoryDbTest, ANewerSchemaAnotherProgramsFileAndDamageAreRefusedByName) {
  const std::string newer = path("newer.sqlite");
  { HistoryDb db(newer, HistoryDb::Open::create); }
  sql(newer, "PRAGMA user_version=99");
  expectRefusal([&] { HistoryDb(newer, HistoryDb::Open::existing); }, "schema 99; this texbench reads schema 3");

  const std::string other = path("other.sqlite");
  sql(other, "CREATE TABLE t(x)");
  expectRefusal([&] { HistoryDb(other, HistoryDb::Open::create); }, "not a texbench history");

  const std::string text = write("text.sqlite", std::string(4096, 'x'));
  expectRefusal([&] { HistoryDb(text, HistoryDb::Open::existing); }, "not a texbench history or is damaged");

  // A real history with its pages overwritten past the header.
  const std::string broken = path("broken.sqlite");
  {
    HistoryDb db(broken, HistoryDb::Open::create);
    std::vector<HistoryRun> runs;
    for (int i = 0; i < 200; ++i) runs.push_back(run("r" + std::to_string(i), "c" + std::to_string(i % 9 + 1), 1.0));
    db.addRuns(runs);
  }
  sql(broken, "PRAGMA wal_checkpoint(TRUNCATE)");
  {
    std::fstream f(broken, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 + 100);
    const std::string junk(8192, '\x7f');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  EXPECT_THROW(HistoryDb(broken, HistoryDb::Open::existing).load(), UsageError);

  expectRefusal([&] { HistoryDb(path("absent.sqlite"), HistoryDb::Open::existing); }, "no history at");
  expectRefusal([&] { HistoryDb(dir_.string(), HistoryDb::Open::create); }, "is a directory");
}

TEST_F(HistoryDbTest, AValueOfTheWrongTypeIsDamageNotZero) {
  const std::string file = path("h.sqlite");
  { HistoryDb(file, HistoryDb::Open::create).addRuns({run("a", "c1", 1.0)}); }
  sql(file, "UPDATE points SET median_ms = 'fast' WHERE series = 1");
  expectRefusal([&] { HistoryDb(file, HistoryDb::Open::existing).load(); }, "points.median_ms of config pom:form=const of run a holds 'fast' where a time in ms above 0 and at most 3.6e6 (an hour) belongs");
  sql(file, "UPDATE points SET median_ms = 5.0 WHERE series = 1");
  expectRefusal([&] { HistoryDb(file, HistoryDb::Open::existing).load(); }, "points.ci_high_ms of config pom:form=const of run a holds '1.01'");
  expectRefusal([&] { HistoryDb(file, HistoryDb::Open::existing).runs(); }, "points.ci_high_ms of config pom:form=const of run a holds '1.01'");
  sql(file, "PRAGMA user_version=-1");
  expectRefusal([&] { HistoryDb(file, HistoryDb::Open::existing); }, "its schema number is -1");
}

TEST(HistoryOrder, GitsOrderWhereItKnowsTheCommitsTheOrderAddedElsewhere) {
  // Added b, x, a, c; git has a before b before c; x is not in the repository.
  const std::vector<StoredCommit> added = {{"bbbbbbbbbbbb", "", 1}, {"x-local", "", 2}, {"aaaaaaaaaaaa", "", 3}, {"cccccccccccc", "", 4}};
  const std::map<std::string, long long> git = {{"aaaaaaaaaaaa", 0}, {"bbbbbbbbbbbb", 1}, {"cccccccccccc", 2}};
  const std::vector<OrderedCommit> order = orderCommits(added, git);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0].id, "aaaaaaaaaaaa");
  EXPECT_EQ(order[1].id, "x-local");
  EXPECT_FALSE(order[1].in_repository);
  EXPECT_EQ(order[2].id, "bbbbbbbbbbbb");
  EXPECT_EQ(order[3].id, "cccccccccccc");
  EXPECT_EQ(orderCommits(added, {})[0].id, "bbbbbbbbbbbb");  // no repository: as added
}

TEST(HistoryAnalysis, OneCommitMovingManySeriesIsOneFindingAndTheWindowDecides) {
  StoredHistory h;
  h.stacks = {{1, "k", "stack k"}};
  for (int s = 0; s < 3; ++s) h.series.push_back({s + 1, 1, "pom:form=" + std::to_string(s), "pom"});
  h.series.push_back({4, 1, "phong:view=45", "phong"});
  for (int c = 0; c < 12; ++c) {
    const std::string id = "c" + std::string(c < 9 ? "0" : "") + std::to_string(c + 1);
    h.commits.push_back({id, "2026-12-" + std::string(c < 9 ? "0" : "") + std::to_string(c + 1) + "T10:00:00Z", c + 1});
    for (int s = 1; s <= 4; ++s) {
      const double wobble = 1 + 0.004 * ((c * 7 + s * 3) % 5 - 2);
      const double ms = (s <= 3 && c >= 6 ? 1.5 : 1.0) * wobble;
      h.points.push_back({s, c + 1, id, ms, ms * 0.995, ms * 1.005, 100, 1, -1, -1, false, ""});
    }
  }
  HistoryQuery q;
  HistoryAnalysis a = analyseHistory(h, {}, q);
  ASSERT_EQ(a.changes.size(), 3u);
  for (const SeriesChange& c : a.changes) {
    EXPECT_EQ(c.view->series->technique, "pom");
    EXPECT_EQ(a.commits[static_cast<std::size_t>(c.after_commit)].id, "c07");
    EXPECT_EQ(a.commits[static_cast<std::size_t>(c.before_commit)].id, "c06");
    EXPECT_EQ(c.series_at_commit, 3);
    EXPECT_TRUE(c.regression());
    EXPECT_FALSE(c.in_window);  // the window is the newest commit, c12
  }
  EXPECT_EQ(a.regressions_in_window(), 0);
  q.since = "c07";
  EXPECT_EQ(analyseHistory(h, {}, q).regressions_in_window(), 3);
  q.since = "2026-12-07";
  EXPECT_EQ(analyseHistory(h, {}, q).regressions_in_window(), 3);
  q.since = "2026-12-08";
  EXPECT_EQ(analyseHistory(h, {}, q).regressions_in_window(), 0);
  q.since = "c7x";
  expectRefusal([&] { analyseHistory(h, {}, q); }, "neither a commit of the history nor a date");
  q.since = "";
  q.config = "^phong";
  EXPECT_TRUE(analyseHistory(h, {}, q).changes.empty());
  // Busy points are left out unless asked for, and counted.
  for (StoredPoint& p : h.points) p.busy = p.series == 1;
  q.config = "";
  a = analyseHistory(h, {}, q);
  EXPECT_EQ(a.busy_left_out, 12);
  EXPECT_EQ(a.changes.size(), 2u);
}

}  // namespace texbench::testing
