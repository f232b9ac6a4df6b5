#pragma once
// --techniques DIR (repeatable) and TEXBENCH_TECHNIQUES: the folders of a user's own techniques,
// read at a command's start into the catalog every later stage looks names up in.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/config_spec.hpp"
#include "techniques/registry.hpp"

namespace texbench {

// Adds --techniques DIR to a command.
void addTechniquesOption(CLI::App& cmd, std::vector<std::string>& folders);

// The folders given, or, where none was, TEXBENCH_TECHNIQUES's (folders separated by ':').
std::vector<std::string> techniqueFolders(const std::vector<std::string>& given);

// The built-ins and those folders (techniqueFolders applied). Throws UsageError, one line.
// `shaders_dir`: --shaders, the built-ins' GLSL from there.
TechniqueCatalog loadCatalog(const std::vector<std::string>& given, const std::string& shaders_dir = "");

// meta.json's "techniques": for each technique the configs use, where it came from ("built-in"
// or its folder) and its content hash, so that two versions of one technique are never
// compared as one without saying so (compare's changed techniques).
nlohmann::ordered_json techniquesMeta(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs);


// Builds, on the current context, every distinct program the configs ask of a folder's
// technique, before anything is measured: a compile error is the user's (exit 2), one line, the
// driver's first diagnostic with the file and line in their folder. The embedded built-ins are
// not rebuilt; a --shaders tree's are, as GLSL from outside.
// With `count_steps` (--count-steps), each march's step-counting program as well.
void checkFolderPrograms(const TechniqueCatalog& catalog, const std::vector<ConfigSpec>& configs, bool count_steps);
// One configuration's programs (nothing for a built-in); `what` says which, in the message.
void checkFolderProgram(const TechniqueInfo& t, const TechniqueConfig& c, const std::string& what);


struct RunData;

// Runs read side by side (matrix, claims) must have measured one version of each technique:
// two runs whose meta.json techniques give one name two hashes are refused, and so is a run
// whose version of a technique differs from the folder given with --techniques (`catalog`'s
// folders). Throws UsageError naming the runs, the technique and both hashes.
void requireOneVersion(const TechniqueCatalog& catalog, const std::vector<RunData>& runs);

}  // namespace texbench
