#pragma once
// The built-in suites, and choosing which configs of a suite a run takes (--filter, --shard).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/pattern.hpp"
#include "suite/config_spec.hpp"

namespace texbench {

struct BuiltinSuite {
  std::string_view name;
  std::string_view description;
  std::string text;  // suite-file syntax
};
// Derived from the techniques known (a folder's technique is in quick, default, full and, as its
// declarations have it, fidelity and steps; claims is the built-ins' alone).
std::vector<BuiltinSuite> builtinSuites(const TechniqueCatalog& catalog);

// A built-in name or a suite file's path. Throws UsageError for an unknown name, a missing file
// or any bad line (named with its line number).
std::vector<ConfigSpec> loadSuite(const TechniqueCatalog& catalog, std::string_view name_or_path);

// Keeps the configs whose name the pattern matches anywhere (core/pattern.hpp). A paired group
// is kept whole if any member matches, so its ratios survive.
std::vector<ConfigSpec> filterConfigs(std::vector<ConfigSpec> configs, const Pattern& pattern);

// The units a run measures, in suite order: each paired group's members together (indices into
// `configs`), each lone config alone. Shards, worker processes and repetitions deal in units.
std::vector<std::vector<std::size_t>> measurementUnits(const std::vector<ConfigSpec>& configs);

struct Shard {
  int index = 0;  // 0-based
  int count = 1;
};
Shard parseShard(std::string_view text);  // "I/N", 1 <= I <= N (1-based on the command line)

// Shard i of n: whole groups (and lone configs) dealt round-robin in suite order, so shards are
// disjoint, cover the suite, and a paired group never straddles two machines.
std::vector<ConfigSpec> shardConfigs(const std::vector<ConfigSpec>& configs, Shard shard);

}  // namespace texbench
