#include "history/history_page.hpp"

#include <string_view>

#include "core/embedded_files.hpp"
#include "report/json_text.hpp"

namespace texbench {
namespace {

std::string_view pageFile(std::string_view name) {
  for (const EmbeddedFile& f : embeddedHistoryPageFiles())
    if (f.path == name) return f.text;
  return {};  // the build embeds both (bench/CMakeLists.txt); a test checks the page draws
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string historyPageHtml(const nlohmann::ordered_json& data) {
  // Inside <script>, "</script" would close the element early and "<!--" can hide the real end
  // from the parser (a config or a label may hold either): every '<' is written as JSON's
  // \u003c, which only a string can hold and which reads back as the same data.
  const std::string json = jsonText(data, -1);
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      safe += "\\u003c";
    else
      safe += c;
  }
  const std::string title = data.contains("title") && data["title"].is_string() ? data["title"].get<std::string>() : "";
  std::string html = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>texbench history: " +
                     escapeHtml(title) + "</title>\n<style>";
  html += pageFile("history.css");
  html += "</style></head>\n<body><div id=\"app\"></div>\n<script id=\"history-data\" type=\"application/json\">";
  html += safe;
  html += "</script>\n<script>";
  html += pageFile("history.js");
  html += "</script>\n</body></html>\n";
  return html;
}

}  // namespace texbench
