#include "cli/history_command.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "history/history_changes.hpp"
#include "history/history_db.hpp"
#include "history/history_git.hpp"
#include "history/history_page.hpp"
#include "history/history_record.hpp"
#include "history/history_report.hpp"
#include "report/json_text.hpp"
#include "report/run_reader.hpp"

namespace texbench {
namespace {

constexpr const char* kDefaultDb = "reports/history.sqlite";

struct HistoryOptions {
  std::string db = kDefaultDb;
  std::string repo = ".";
  std::vector<std::string> inputs;  // add: run directories; merge: databases
  std::string commit;
  std::string format = "text";
  std::string out = "reports/history";
  HistoryQuery query;
};

void checkQuery(const HistoryQuery& q) {
  if (!(q.settings.min_change >= 0 && q.settings.min_change < 1))
    throw UsageError("--min-change is a fraction in [0, 1), e.g. 0.02 for 2%");
  if (!(q.settings.p_value > 0 && q.settings.p_value < 1))
    throw UsageError("--p-value is a probability in (0, 1), e.g. 0.001");
}

void checkFormat(const std::string& format, bool markdown) {
  if (format == "text" || format == "json" || (markdown && format == "markdown")) return;
  throw UsageError("--format '" + format + "': use text" + (markdown ? ", markdown" : "") + " or json");
}

// Every run read and checked before the database is opened: a bad one among several files
// none of them.
int add(const HistoryOptions& o) {
  std::vector<HistoryRun> runs;
  std::optional<ResolvedCommit> given;
  if (!o.commit.empty()) {
    given = resolveCommit(o.repo, o.commit);
    if (!given && !validCommitName(o.commit))
      throw UsageError("--commit " + quoteValue(o.commit) +
                       " is not a commit name: a hash, a ref git knows in --repo, or letters, digits, . _ / -");
  }
  // A full hash git does not know here is still a commit's: filed by its 12 digits, as a build
  // of that commit files itself, so the two are one commit of the history.
  std::string commit = o.commit;
  if (!given && commit.size() > 12 &&
      std::all_of(commit.begin(), commit.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); }))
    commit = commit.substr(0, 12);
  for (const std::string& dir : o.inputs) {
    const RunData run = readRun(dir, Samples::skipped);
    requireSchema(run);
    requireFinished(run);
    HistoryRun r = historyRunOf(run, given ? given->id : commit);
    // A name git does not know is dated by the run (when it was measured).
    r.commit_time = given ? given->time : o.commit.empty() ? r.commit_time : r.date;
    runs.push_back(std::move(r));
  }
  HistoryDb db(o.db, HistoryDb::Open::create);
  const AddOutcome added = db.addRuns(runs);
  int busy = 0;
  for (const HistoryRun& r : runs)
    for (const HistoryPoint& p : r.points) busy += p.busy;
  std::cout << "history: filed " << added.added << " run" << (added.added == 1 ? "" : "s") << " (" << added.points
            << " points) in " << o.db;
  if (!runs.empty()) std::cout << " under " << runs.front().commit << (runs.size() > 1 && o.commit.empty() ? " and others" : "");
  std::cout << '\n';
  for (const std::string& id : added.duplicates) std::cout << "history: run " << id << " is there already; left as it was\n";
  if (busy > 0)
    std::cout << "history: " << busy << " points were measured while the machine was busy: kept, marked, and left out "
                 "of `history changes` unless --include-busy\n";
  return 0;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat x{}, y{};
  return ::stat(a.c_str(), &x) == 0 && ::stat(b.c_str(), &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

int merge(const HistoryOptions& o) {
  std::vector<HistoryRun> runs;
  for (const std::string& source : o.inputs) {
    if (sameFile(source, o.db)) throw UsageError("history merge: " + source + " is --db itself; give the other files");
    const HistoryDb from(source, HistoryDb::Open::read_only);
    std::vector<HistoryRun> more = from.runs();
    runs.insert(runs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  HistoryDb db(o.db, HistoryDb::Open::create);
  const AddOutcome added = db.addRuns(runs);
  std::cout << "history: merged " << added.added << " run" << (added.added == 1 ? "" : "s") << " (" << added.points
            << " points) from " << o.inputs.size() << " file" << (o.inputs.size() == 1 ? "" : "s") << " into " << o.db
            << "; " << added.duplicates.size() << " were there already\n";
  return 0;
}

struct Loaded {
  StoredHistory history;
  HistoryAnalysis analysis;
};
// Opened for writing (an older schema is brought forward), read whole in one transaction.
std::unique_ptr<Loaded> loadAnalysed(const HistoryOptions& o) {
  checkQuery(o.query);
  HistoryQuery q = o.query;
  // --since HEAD~5, a tag, a branch: the commit git says it names (a date is left to the analysis).
  const bool date = q.since.size() >= 5 && std::isdigit(static_cast<unsigned char>(q.since[0])) && q.since[4] == '-';
  if (!q.since.empty() && !date)
    if (const std::optional<ResolvedCommit> r = resolveCommit(o.repo, q.since)) q.since = r->id;
  auto l = std::make_unique<Loaded>();
  l->history = HistoryDb(o.db, HistoryDb::Open::existing).load();
  l->analysis = analyseHistory(l->history, commitPositions(o.repo), q);
  return l;
}

int list(HistoryOptions o) {
  checkFormat(o.format, false);
  o.query.include_busy = true;  // a listing counts every point, busy ones too
  const auto l = loadAnalysed(o);
  if (o.format == "json")
    std::cout << jsonText(listJson(l->history, l->analysis, o.db)) << '\n';
  else
    std::cout << listText(l->history, l->analysis, o.db);
  return 0;
}

int changes(const HistoryOptions& o) {
  checkFormat(o.format, true);
  const auto l = loadAnalysed(o);
  if (o.format == "json")
    std::cout << jsonText(changesJson(l->analysis, o.db, o.query)) << '\n';
  else
    std::cout << changesText(l->analysis, o.db, o.query, o.format == "markdown");
  const int regressions = l->analysis.regressions_in_window();
  if (regressions == 0) {
    // A window with nothing in it judged nothing: exit 3, so a CI job's pass is always a verdict.
    const std::string why = l->analysis.unjudgedReason();
    if (!why.empty()) {
      std::cerr << "texbench: history changes: nothing was judged in the window (" << l->analysis.window
                << "): " << why << '\n';
      return static_cast<int>(ExitCode::nothing_judged);
    }
  }
  if (regressions > 0) {
    std::cerr << "texbench: history changes: " << regressions << " series regressed in the window ("
              << l->analysis.window << ")\n";
    return static_cast<int>(ExitCode::failure);
  }
  return 0;
}

int page(const HistoryOptions& o) {
  const auto l = loadAnalysed(o);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec || !std::filesystem::is_directory(o.out, ec))
    throw UsageError("cannot make --out " + o.out + " a directory; give a directory you can write");
  const std::string file = (std::filesystem::path(o.out) / "index.html").string();
  writeFileAtomically(file, historyPageHtml(pageData(l->analysis, o.db, o.query)));
  std::cout << file << '\n';
  return 0;
}

// What every reader would refuse, found without writing the file or needing a run: a file that
// is not SQLite, another program's, of a newer schema, or holding a value texbench would not have
// written. The gate asks before it builds the base or measures (scripts/gate --record).
int check(const HistoryOptions& o) {
  const HistoryDb db(o.db, HistoryDb::Open::inspect);
  const StoredHistory h = db.load();
  const int schema = db.schemaAsOpened();
  std::cout << "history: " << o.db << " is "
            << (schema == 0 ? std::string("an empty file (history add makes it a history)")
                            : "a texbench history of schema " + std::to_string(schema) +
                                  (schema < kHistorySchema ? " (the next write brings it forward to " +
                                                                 std::to_string(kHistorySchema) + ")"
                                                           : ""))
            << ": " << h.runs.size() << " run" << (h.runs.size() == 1 ? "" : "s") << ", " << h.points.size()
            << " point" << (h.points.size() == 1 ? "" : "s") << ", every value as texbench writes it\n";
  return 0;
}

void dbOption(CLI::App* cmd, HistoryOptions& o) {
  cmd->add_option("--db", o.db, std::string("The history file (default ") + kDefaultDb + ")");
}
void repoOption(CLI::App* cmd, HistoryOptions& o) {
  cmd->add_option("--repo", o.repo,
                  "A git checkout whose history orders the commits (default: the current directory; "
                  "commits it does not know keep the order they were added in)")
      ->check(CLI::ExistingDirectory);  // a path that is no folder would order nothing, silently
}
void queryOptions(CLI::App* cmd, HistoryOptions& o) {
  cmd->add_option("--config", o.query.config, "Only configs this pattern matches (RE2, searched anywhere in the name)");
  cmd->add_option("--since", o.query.since,
                  "The window the exit status judges: a commit (and every later one) or a date "
                  "(YYYY-MM-DD); default the newest commit alone");
  cmd->add_option("--min-change", o.query.settings.min_change,
                  "The smallest change reported, as a fraction (default 0.02: 2%)");
  cmd->add_option("--p-value", o.query.settings.p_value, "The significance a change needs (default 0.001)");
  cmd->add_flag("--include-busy", o.query.include_busy,
                "Take points measured while the machine was busy (left out by default)");
}

}  // namespace

std::function<int()> addHistoryCommand(CLI::App& app) {
  CLI::App* history = app.add_subcommand("history", "Frame times across commits: add runs, find change points, draw trends");
  history->require_subcommand(1);
  auto o = std::make_shared<HistoryOptions>();

  CLI::App* add_cmd = history->add_subcommand("add", "File finished runs in the history (one transaction)");
  add_cmd->add_option("runs", o->inputs, "Run directories texbench run or ab wrote")->required();
  dbOption(add_cmd, *o);
  add_cmd->add_option("--commit", o->commit,
                      "File the runs under this commit instead of the one that built them (a hash, a ref, or a name)");
  repoOption(add_cmd, *o);

  CLI::App* merge_cmd = history->add_subcommand("merge", "Add other history files' runs (duplicates known by run id)");
  merge_cmd->add_option("sources", o->inputs, "History files to read")->required();
  dbOption(merge_cmd, *o);

  CLI::App* check_cmd = history->add_subcommand(
      "check", "Check a history file whole without writing it: exit 0 when every command can read it, 2 with why not");
  dbOption(check_cmd, *o);

  CLI::App* list_cmd = history->add_subcommand("list", "Series, points and commits covered");
  dbOption(list_cmd, *o);
  repoOption(list_cmd, *o);
  list_cmd->add_option("--format", o->format, "text (default) or json");

  CLI::App* changes_cmd = history->add_subcommand("changes", "Change points per series; exit 1 when one in the window regressed, 3 when nothing there could be judged");
  dbOption(changes_cmd, *o);
  repoOption(changes_cmd, *o);
  queryOptions(changes_cmd, *o);
  changes_cmd->add_option("--format", o->format, "text (default), markdown or json");

  CLI::App* page_cmd = history->add_subcommand("page", "A page of trends and change points: DIR/index.html");
  dbOption(page_cmd, *o);
  repoOption(page_cmd, *o);
  queryOptions(page_cmd, *o);
  page_cmd->add_option("--out", o->out, "Directory for index.html (default reports/history)");

  return [=]() -> int {
    if (!history->parsed()) return -1;
    if (add_cmd->parsed()) return add(*o);
    if (merge_cmd->parsed()) return merge(*o);
    if (check_cmd->parsed()) return check(*o);
    if (list_cmd->parsed()) return list(*o);
    if (changes_cmd->parsed()) return changes(*o);
    return page(*o);
  };
}

}  // namespace texbench
