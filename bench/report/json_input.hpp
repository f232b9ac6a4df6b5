#pragma once
// A JSON file from outside (a run's or compile run's meta.json), read through the one file
// reader (core/input_file.hpp) and parsed with its nesting bounded while it is parsed: texbench
// writes 4 levels at most, and a hostile file of 64 MiB of '[' would otherwise build 64 million
// nested arrays before any check could look (issue 28's review).
#include <string>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {

inline constexpr int kMaxJsonDepth = 64;

// The document, which must be an object. Throws UsageError naming `path`: not a regular file,
// too large, not JSON (the parser's reason), nested deeper than kMaxJsonDepth, not an object.
// `what` ends the refusals a reader cannot act on ("is it a meta.json texbench wrote?").
// `max_bytes`: kMaxJsonBytes (64 MiB) for a meta.json; a frontier.json of 10^5 rows is larger.
nlohmann::ordered_json readJsonObject(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxJsonBytes);

// A JSON value as a message quotes it (core/errors.hpp's quoteValue): a string as its text, not
// its JSON spelling (kind 'run', never kind '"run"'), anything else as JSON.
template <typename Json>
std::string jsonValueText(const Json& v) {
  return v.is_string() ? quoteValue(v.template get_ref<const std::string&>()) : quoteValue(v.dump(-1, ' ', false, Json::error_handler_t::replace));
}

}  // namespace texbench
