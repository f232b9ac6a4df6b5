#pragma once
// A JSON file from outside (a run's or compile run's meta.json), read through the one file
// reader (core/input_file.hpp) and parsed with its nesting bounded while it is parsed: texbench
// writes 4 levels at most, and a hostile file of 64 MiB of '[' would otherwise build 64 million
// nested arrays before any check could look (issue 28's review).
#include <string>

#include <nlohmann/json.hpp>

namespace texbench {

inline constexpr int kMaxJsonDepth = 64;

// The document, which must be an object. Throws UsageError naming `path`: not a regular file,
// too large, not JSON (the parser's reason), nested deeper than kMaxJsonDepth, not an object.
// `what` ends the refusals a reader cannot act on ("is it a meta.json texbench wrote?").
nlohmann::ordered_json readJsonObject(const std::string& path, const std::string& what);

}  // namespace texbench
