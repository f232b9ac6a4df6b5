#include "cli/merge_command.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "core/errors.hpp"
#include "report/run_merge.hpp"
#include "report/run_writer.hpp"

namespace texbench {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> runs;
  std::string out;
  bool allow_partial = false;
  bool quiet = false;
};

int merge(const MergeOptions& o) {
  if (o.out.empty()) throw UsageError("merge needs --out DIR for the merged run");
  std::error_code ec;
  if (fs::exists(o.out, ec) && !(fs::is_directory(o.out, ec) && fs::is_empty(o.out, ec)))
    throw UsageError("--out " + o.out + " exists and is not empty; choose a new directory");
  std::vector<RunData> runs;
  for (const std::string& dir : o.runs) {
    runs.push_back(readRun(dir));
    requireFinished(runs.back());  // a shard killed mid-run would merge as a whole one
  }
  const RunData merged = mergeRuns(runs, o.allow_partial);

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
    for (const RunData& run : runs) {
      for (const char* sub : {"images", "logs"}) {
        const fs::path from = fs::path(run.dir) / sub;
        if (!fs::is_directory(from, ec)) continue;
        fs::create_directories(temp / sub);
        fs::copy(from, temp / sub, fs::copy_options::overwrite_existing | fs::copy_options::recursive);
      }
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
