#pragma once
// The reporters of a history: `history changes` as text, markdown (a CI job's summary) or JSON,
// `history list` as text or JSON, and the page's data. Each reads the plain analysis and writes
// a document; nothing here looks at the database.
#include <string>

#include <nlohmann/json.hpp>

#include "history/history_changes.hpp"

namespace texbench {

// A series' identity across databases: its stack key and config, hashed (16 hex digits).
std::string seriesId(const StoredStack& stack, const StoredSeries& series);

std::string changesText(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q, bool markdown);
nlohmann::ordered_json changesJson(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q);

// What `history list` says: commits covered, stacks, series with their point counts.
std::string listText(const StoredHistory& h, const HistoryAnalysis& a, const std::string& db);
nlohmann::ordered_json listJson(const StoredHistory& h, const HistoryAnalysis& a, const std::string& db);

// The page's DATA (bench/history/page/history.js reads it).
nlohmann::ordered_json pageData(const HistoryAnalysis& a, const std::string& db, const HistoryQuery& q);

}  // namespace texbench
