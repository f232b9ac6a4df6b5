#include "cli/parse_errors.hpp"

#include <regex>

#include "core/errors.hpp"

namespace texbench {
namespace {

// What an option's value must be, from CLI11's type name of it ("INT", "UINT", "FLOAT").
std::string whatItTakes(const CLI::App* sub, const std::string& name) {
  const CLI::Option* option = sub != nullptr ? sub->get_option_no_throw(name) : nullptr;
  const std::string type = option != nullptr ? option->get_type_name() : "";
  if (type.find("UINT") != std::string::npos) return "a whole number, 0 or more";
  if (type.find("INT") != std::string::npos) return "a whole number";
  if (type.find("FLOAT") != std::string::npos) return "a number";
  return "a value it takes";
}

}  // namespace

std::string parseErrorMessage(const CLI::App& app, const std::string& command, const CLI::ParseError& e) {
  const CLI::App* sub = nullptr;
  try {
    if (!command.empty()) sub = app.get_subcommand(command);
  } catch (const CLI::OptionNotFound&) {
  }
  const std::string help = command.empty() || sub == nullptr ? "texbench --help" : "texbench " + command + " --help";
  const std::string what = oneLine(e.what());
  std::smatch m;
  std::string line;
  // CLI11 2.x's texts (Debian 12's libcli11-dev), each matched whole or left as it is.
  if (std::regex_match(what, m, std::regex(R"(Could not convert: (\S+) = (.*))")))
    line = m[1].str() + " " + quoteValue(m[2].str()) + " is not " + whatItTakes(sub, m[1].str());
  else if (std::regex_match(what, m, std::regex(R"((\S+): At Most 1 required but received (\d+))")))
    line = m[1].str() + " is given " + m[2].str() + " times; give it once";
  else if (std::regex_match(what, m, std::regex(R"((\S+): At Most (\d+) required but received (\d+))")))
    line = m[1].str() + " takes at most " + m[2].str() + " values, not " + m[3].str();
  else if (std::regex_match(what, m, std::regex(R"((\S+): \d+ required \S+ missing)")))
    line = m[1].str() + " needs a value";
  else
    line = what;
  return line + "; see '" + help + "'";
}

}  // namespace texbench
