#pragma once
// The history page: one self-contained index.html (opens from disk, no network), its data the
// analysis as JSON and its drawing bench/history/page/history.js, both inline.
#include <string>

#include <nlohmann/json.hpp>

namespace texbench {

std::string historyPageHtml(const nlohmann::ordered_json& data);

}  // namespace texbench
