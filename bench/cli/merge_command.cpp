#include "cli/merge_command.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "report/run_reader.hpp"
#include "report/run_merge.hpp"
#include "report/run_writer.hpp"
#include "suite/suites.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

// A file of a shard's images/ or logs/ and where the merged run keeps it.
struct CopyItem {
  fs::path from, to;
};

// The files of a shard's images/ and logs/ (texbench writes files there and nothing else, one
// level deep), found before anything is written: a symbolic link, a FIFO, a device or a loop
// of links is a damaged shard, refused naming it, where fs::copy used to fail half-way with the
// library's raw message (issue 28).
void collectFiles(const fs::path& from, const fs::path& to, const std::string& prefix, std::vector<CopyItem>& out) {
  std::error_code ec;
  const fs::file_status dir_status = fs::symlink_status(from, ec);
  if (ec || !fs::exists(dir_status)) return;  // a run without images or logs
  if (!fs::is_directory(dir_status))
    throw UsageError("shard path '" + from.string() + "' is a " + std::string(fileKind(dir_status.type())) +
                     ", not a directory; remove it, or run the shard again");
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (!fs::is_regular_file(st)) {
      throw UsageError("shard file '" + it->path().string() + "' is a " + std::string(fileKind(st.type())) +
                       ", not a file texbench writes there; remove it, or run the shard again");
    }
    out.push_back({it->path(), to / (prefix + it->path().filename().string())});
  }
  if (ec) throw UsageError("cannot list '" + from.string() + "': " + ec.message());
}

struct MergeOptions {
  std::vector<std::string> runs;
  std::string out;
  bool allow_partial = false;
  bool quiet = false;
};

int merge(const MergeOptions& o) {
  if (o.out.empty()) throw UsageError("merge needs --out DIR for the merged run");
  requireNewOrEmptyDir("--out", o.out);
  std::error_code ec;
  std::vector<RunData> runs;
  for (const std::string& dir : o.runs) {
    runs.push_back(readRun(dir));
    requireFinished(runs.back());  // a shard killed mid-run would merge as a whole one
  }
  const RunData merged = mergeRuns(runs, o.allow_partial);
  // Images are named by config, unique across shards; each shard's launches number their logs
  // from 0 (u0-r0.log), so with several shards a log keeps its shard in its name.
  std::vector<CopyItem> files;
  for (const RunData& run : runs) {
    const std::string shard = metaText(run.meta, "shard");
    const std::string prefix =
        runs.size() > 1 && !shard.empty() ? "shard" + std::to_string(parseShard(shard).index + 1) + "-" : "";
    collectFiles(fs::path(run.dir) / "images", "images", "", files);
    collectFiles(fs::path(run.dir) / "logs", "logs", prefix, files);
  }
  std::set<fs::path> names;
  for (const CopyItem& f : files)
    if (!names.insert(f.to).second)
      throw UsageError("two shards hold '" + f.to.string() + "' (" + f.from.string() + "): not shards of one run");

  // Written beside the destination and renamed into place: a merge that fails half-way leaves
  // no half-merged directory.
  const fs::path dest = fs::absolute(o.out);
  const fs::path temp = dest.parent_path() / ("." + dest.filename().string() + ".merging-" + std::to_string(::getpid()));
  fs::create_directories(temp, ec);
  if (ec) throw UsageError("cannot create '" + temp.string() + "': " + ec.message());
  try {
    {
      RunWriter writer(temp.string(), merged.meta);
      for (const ConfigResult& r : merged.results) writer.add(r);
      writer.finish(merged.meta["status"].get<std::string>(), {});
    }
    for (const CopyItem& f : files) {
      fs::create_directories(temp / f.to.parent_path(), ec);
      if (!ec) fs::copy_file(f.from, temp / f.to, fs::copy_options::overwrite_existing, ec);
      if (ec) throw WriteError("cannot copy '" + f.from.string() + "' into the merged run: " + ec.message());
    }
    // What merge wrote, read back as every later command will read it: a merge never leaves a
    // run that compare would refuse (issue 28: a shard's 1e-320 ms written as 0.000000).
    try {
      readRun(temp.string());
    } catch (const UsageError& e) {
      throw UsageError(std::string("the merged run would not read back, so none is written: ") + e.what());
    }
    if (fs::exists(dest, ec)) fs::remove(dest);  // the empty directory checked above
    fs::rename(temp, dest);
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  if (!o.quiet) {
    std::cerr << "texbench: merged " << runs.size() << " runs, " << merged.results.size() << " configs, into "
              << o.out << "/\n";
  }
  return 0;
}

}  // namespace

std::function<int()> addMergeCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("merge", "Join the run directories of a suite's shards into one");
  auto o = std::make_shared<MergeOptions>();
  cmd->add_option("runs", o->runs, "Run directories, one per shard (texbench run --shard I/N)")->required();
  cmd->add_option("--out", o->out, "Directory for the merged run (new or empty)")->required();
  cmd->add_flag("--allow-partial", o->allow_partial, "Merge even when some shards are missing");
  cmd->add_flag("--quiet", o->quiet, "No summary line on stderr");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    return merge(*o);
  };
}

}  // namespace texbench
