#pragma once
// A JSON document as the text texbench writes or prints. A byte that is not UTF-8 (a config
// name from a suite file, a path from the command line) becomes U+FFFD instead of throwing
// nlohmann's type_error 316 half-way through a report (issue 28): the arguments and suite files
// are checked for UTF-8 where they come in, and this is the backstop for what slips past.
#include <string>

namespace texbench {

template <class Json>
std::string jsonText(const Json& doc, int indent = 2) {
  return doc.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace texbench
