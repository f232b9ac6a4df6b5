// texbench: benchmarks texture-mapping techniques on headless OpenGL.
// Exit codes: 0 success, 1 the run failed, 2 bad input or an environment that cannot serve it.
#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "cli/info_command.hpp"
#include "core/errors.hpp"

namespace {

int fail(texbench::ExitCode code, const std::string& message) {
  std::cerr << "texbench: " << message << '\n';
  return static_cast<int>(code);
}

}  // namespace

int main(int argc, char** argv) {
  using texbench::ExitCode;
  CLI::App app{"texbench: what does a texture-mapping technique cost, and is it worth it?"};
  app.set_version_flag("--version", "texbench " TEXBENCH_VERSION);
  app.require_subcommand(1);
  std::vector<std::function<int()>> commands{texbench::addInfoCommand(app)};
  // CLI11 would call an unknown word "a missing subcommand"; name it instead.
  const auto known = [&app](const std::string& word) {
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->check_name(word)) return true;
    }
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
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
    return fail(ExitCode::bad_input, texbench::oneLine(e.what()) + "; see 'texbench --help'");
  }
  try {
    for (const auto& run : commands) {
      const int rc = run();
      if (rc >= 0) return rc;
    }
    return fail(ExitCode::bad_input, "no command given; see 'texbench --help'");
  } catch (const texbench::UsageError& e) {
    return fail(ExitCode::bad_input, texbench::oneLine(e.what()));
  } catch (const texbench::EnvironmentError& e) {
    return fail(ExitCode::bad_input, texbench::oneLine(e.what()));
  } catch (const texbench::ShaderError& e) {
    return fail(ExitCode::failure, e.what());  // multi-line on purpose: one diagnostic a line
  } catch (const std::exception& e) {
    return fail(ExitCode::failure, texbench::oneLine(e.what()));
  }
}
