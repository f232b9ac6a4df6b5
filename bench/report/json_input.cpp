#include "report/json_input.hpp"

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {

nlohmann::ordered_json readJsonObject(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const std::string text = readInputFile(path, max_bytes);
  // The callback sees each value's depth as the parser reaches it, so the refusal comes at the
  // 65th '[' and not after the whole document is built.
  const nlohmann::ordered_json::parser_callback_t bounded = [&](int depth, nlohmann::ordered_json::parse_event_t,
                                                                nlohmann::ordered_json&) {
    if (depth > kMaxJsonDepth)
      throw UsageError(path + " nests values more than " + std::to_string(kMaxJsonDepth) + " levels deep; " + what);
    return true;
  };
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw UsageError(path + " is empty; " + what);
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(text, bounded);
  } catch (const nlohmann::json::parse_error& e) {
    // The parser's own words without its "[json.exception.parse_error.101] parse error" tag:
    // where, and what it met there.
    std::string why = oneLine(e.what());
    const std::size_t at = why.find(" at ");
    if (why.starts_with("[json.exception.") && at != std::string::npos) why.erase(0, at + 1);
    throw UsageError(path + " is not valid JSON (" + why + "); " + what);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(path + " is not valid JSON; " + what);
  }
  if (!doc.is_object()) throw UsageError(path + " is not a JSON object; " + what);
  return doc;
}

}  // namespace texbench
