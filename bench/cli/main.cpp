// texbench: benchmarks texture-mapping techniques on headless OpenGL.
// Exit codes: 0 success, 1 the run failed, 2 bad input or an environment that cannot serve it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "cli/ab_command.hpp"
#include "cli/claims_command.hpp"
#include "cli/compare_command.hpp"
#include "cli/compile_command.hpp"
#include "cli/info_command.hpp"
#include "cli/inspect_command.hpp"
#include "cli/list_command.hpp"
#include "cli/matrix_command.hpp"
#include "cli/merge_command.hpp"
#include "cli/render_command.hpp"
#include "cli/run_command.hpp"
#include "cli/shaders_command.hpp"
#include "core/errors.hpp"

namespace texbench {
namespace {

// Every error ends here: one printable line (a shader's log keeps its lines: one diagnostic each).
int fail(ExitCode code, const std::string& message, bool lines = false) {
  std::cerr << "texbench: " << (lines ? message : printableMessage(message)) << '\n';
  return static_cast<int>(code);
}

bool isCommand(const CLI::App& app, const std::string& word) {
  const auto subs = app.get_subcommands({});
  return std::any_of(subs.begin(), subs.end(),
                     [&word](const CLI::App* sub) { return sub->check_name(word); });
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
      addClaimsCommand(app)};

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
    return fail(ExitCode::bad_input, oneLine(e.what()) + "; see 'texbench --help'");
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
  try {
    return texbench::run(argc, argv);
  } catch (const texbench::UsageError& e) {
    return fail(ExitCode::bad_input, oneLine(e.what()));
  } catch (const texbench::EnvironmentError& e) {
    return fail(ExitCode::bad_input, oneLine(e.what()));
  } catch (const texbench::ShaderError& e) {
    return fail(ExitCode::failure, e.what(), true);  // multi-line on purpose: one diagnostic a line
  } catch (const std::exception& e) {
    return fail(ExitCode::failure, oneLine(e.what()));
  } catch (...) {
    return fail(ExitCode::failure, "unexpected error");
  }
}
