// texbench: benchmarks texture-mapping techniques on headless OpenGL.
// Exit codes: 0 success, 1 the run failed, 2 bad input or an environment that cannot serve it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <functional>
#include <new>
#include <iostream>
#include <string>
#include <vector>

#include "cli/ab_command.hpp"
#include "cli/check_command.hpp"
#include "cli/claims_command.hpp"
#include "cli/compare_command.hpp"
#include "cli/compile_command.hpp"
#include "cli/frontier_command.hpp"
#include "cli/history_command.hpp"
#include "cli/info_command.hpp"
#include "cli/inspect_command.hpp"
#include "cli/list_command.hpp"
#include "cli/matrix_command.hpp"
#include "cli/merge_command.hpp"
#include "cli/new_technique_command.hpp"
#include "cli/parse_errors.hpp"
#include "cli/render_command.hpp"
#include "cli/run_command.hpp"
#include "cli/shaders_command.hpp"
#include "core/allocator.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

// Every error ends here: one printable line (a shader's log keeps its lines: one diagnostic each).
int fail(ExitCode code, const std::string& message, bool lines = false) {
  constexpr std::string_view prefix = "texbench: ";
  std::cerr << prefix << (lines ? message : printableMessage(message, kMaxMessage - prefix.size())) << '\n';
  return static_cast<int>(code);
}

bool isCommand(const CLI::App& app, const std::string& word) {
  const auto subs = app.get_subcommands({});
  return std::any_of(subs.begin(), subs.end(),
                     [&word](const CLI::App* sub) { return sub->check_name(word); });
}

// Which option (or which argument) argv[i] gives an empty value to ("" when it gives none). An
// empty value is never meant as the default: `--db ''` would be SQLite's temporary database,
// deleted on close, `--shaders ''` the built-ins, `--commit ''` the build's own commit (issue
// 42). Read from argv, not from CLI11's results, which hold '' for a bare `list --techniques`
// as well.
std::string emptyValueOf(char** argv, int i) {
  const std::string_view arg(argv[i]);
  if (arg.starts_with("--") && arg.size() > 3 && arg.back() == '=' && arg.find('=') == arg.size() - 1)
    return std::string(arg.substr(0, arg.size() - 1));
  if (!arg.empty()) return {};
  if (i > 1 && argv[i - 1][0] == '-' && std::string_view(argv[i - 1]).find('=') == std::string_view::npos)
    return argv[i - 1];
  return "argument " + std::to_string(i) + (i > 1 ? std::string(" (after '") + argv[i - 1] + "')" : "");
}

int run(int argc, char** argv) {
  CLI::App app{"texbench: what does a texture-mapping technique cost, and is it worth it?"};
  app.set_version_flag("--version", "texbench " TEXBENCH_VERSION);
  app.require_subcommand(1);
  // Each entry runs its command when it was the one parsed, else returns -1.
  const std::vector<std::function<int()>> commands{
      addInfoCommand(app, std::vector<std::string>(argv, argv + argc)),
      addListCommand(app),
      addInspectCommand(app),
      addRenderCommand(app),
      addShadersCommand(app),
      addRunCommand(app, std::vector<std::string>(argv, argv + argc)),
      addMergeCommand(app),
      addCompareCommand(app),
      addAbCommand(app, std::vector<std::string>(argv, argv + argc)),
      addMatrixCommand(app),
      addCompileCommand(app, std::vector<std::string>(argv, argv + argc)),
      addClaimsCommand(app),
      addCheckCommand(app),
      addFrontierCommand(app, std::vector<std::string>(argv, argv + argc)),
      addNewTechniqueCommand(app),
      addHistoryCommand(app)};

  // Every argument may end up in a report (meta.json's command line, a config's name, a path),
  // and JSON holds UTF-8 only: refused here, before anything is written, not by the JSON writer
  // half-way through a run (issue 28: a non-UTF-8 --out left a claimed, empty directory).
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (const std::size_t at = firstNonUtf8(arg); at != std::string_view::npos)
      return fail(ExitCode::bad_input, "argument " + std::to_string(i) + " " + quoteValue(arg, 200) +
                                           " is not UTF-8 text (byte " + std::to_string(at + 1) +
                                           "); texbench's reports are JSON: give names and paths in UTF-8");
  }
  for (int i = 1; i < argc; ++i)
    if (const std::string name = emptyValueOf(argv, i); !name.empty())
      return fail(ExitCode::bad_input, name + " is given an empty value; give one, or leave it out for its default");
  // CLI11 would call an unknown word "a missing subcommand"; name it instead.
  if (argc > 1 && argv[1][0] != '-' && !isCommand(app, argv[1])) {
    return fail(ExitCode::bad_input, std::string("unknown command '") + argv[1] + "'; see 'texbench --help'");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(ExitCode::bad_input, parseErrorMessage(app, argc > 1 ? argv[1] : "", e));
  }
  for (const auto& command : commands) {
    const int rc = command();
    if (rc >= 0) return rc;
  }
  return fail(ExitCode::bad_input, "no command given; see 'texbench --help'");
}

}  // namespace
}  // namespace texbench

int main(int argc, char** argv) {
  using texbench::ExitCode;
  using texbench::fail;
  using texbench::oneLine;
  // Before any driver loads: a frame's cost must not depend on what the process drew before it
  // (core/allocator.hpp).
  texbench::keepFreedMemory();
  try {
    return texbench::run(argc, argv);
  } catch (const texbench::UsageError& e) {
    return fail(ExitCode::bad_input, oneLine(e.what()));
  } catch (const texbench::EnvironmentError& e) {
    return fail(ExitCode::bad_input, oneLine(e.what()));
  } catch (const texbench::ShaderError& e) {
    return fail(ExitCode::failure, e.what(), true);  // multi-line on purpose: one diagnostic a line
  } catch (const texbench::WriteError& e) {
    return fail(ExitCode::failure, oneLine(e.what()));
  } catch (const texbench::ModuleError& e) {
    return fail(ExitCode::failure, oneLine(e.what()));
  } catch (const texbench::GlError& e) {
    return fail(ExitCode::failure, oneLine(e.what()));
  } catch (const std::bad_alloc&) {
    return fail(ExitCode::failure, "out of memory; a smaller input, or a machine with more memory");
  } catch (const std::exception& e) {
    // Not one of texbench's errors: a library's own text would read as if it were the answer
    // (issue 28: "[json.exception.type_error.316] ..."). Say that it is a fault of texbench's.
    return fail(ExitCode::failure, std::string("internal error, please report it with the command line: ") +
                                       oneLine(e.what()));
  } catch (...) {
    return fail(ExitCode::failure, "unexpected error");
  }
}
