// Issue 41: image I/O and OSMesa loaded when they are needed. A command that touches no image
// file maps neither OpenImageIO nor libOSMesa (the dynamic loader's own account, LD_DEBUG=libs,
// is the oracle); every image path still works; a missing or broken image module is one line,
// exit 1, on the commands that need it, and changes nothing for the rest.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"
#include "support/scratch_dir.hpp"

namespace texbench::testing {
namespace {

namespace fs = std::filesystem;
using ImageModule = ScratchDir;

// The libraries the loader loaded for a command, as LD_DEBUG=libs reports them ("calling
// init: /path/lib.so" once per library initialised).
std::string loaded(const CommandResult& r) {
  std::string out;
  for (const std::string& line : lines(r.err))
    if (line.find("calling init:") != std::string::npos) out += line + "\n";
  return out;
}

}  // namespace

TEST_F(ImageModule, ACommandThatTouchesNoImageMapsNeitherOpenImageIONorOsmesa) {
  const CommandResult version = runTexbench({"--version"}, {{"LD_DEBUG", "libs"}});
  ASSERT_EQ(version.exit_code, 0) << version.err;
  const std::string libs = loaded(version);
  ASSERT_NE(libs.find("libc.so"), std::string::npos) << "LD_DEBUG=libs reports here: " << version.err.substr(0, 400);
  EXPECT_EQ(libs.find("libOpenImageIO"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libOSMesa"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libtexbench_image"), std::string::npos) << libs;
  // A history command: list of a new, empty history.
  const CommandResult add = runTexbench({"history", "add", TEXBENCH_RUN_FIXTURE, "--db", path("h.sqlite"),
                                         "--commit", "c1"},
                                        {{"LD_DEBUG", "libs"}});
  ASSERT_EQ(add.exit_code, 0) << add.err.substr(add.err.size() > 600 ? add.err.size() - 600 : 0);
  EXPECT_EQ(loaded(add).find("libOpenImageIO"), std::string::npos) << loaded(add);
  // An image written: the module, and OpenImageIO with it, come in then.
  const CommandResult render = runTexbench({"render", "--technique", "phong", "--size", "16x16", "--out", path("p.png")},
                                           {{"LD_DEBUG", "libs"}});
  ASSERT_EQ(render.exit_code, 0) << render.err.substr(render.err.size() > 600 ? render.err.size() - 600 : 0);
  EXPECT_NE(loaded(render).find("libtexbench_image.so"), std::string::npos) << loaded(render);
  EXPECT_NE(loaded(render).find("libOpenImageIO"), std::string::npos) << loaded(render);
  EXPECT_TRUE(fs::is_regular_file(path("p.png")));
}

TEST_F(ImageModule, AMissingOrBrokenModuleIsOneLineExitOneWhereImagesAreNeededAndNothingElseChanges) {
  std::ofstream(path("broken.so")) << "not a shared library";
  for (const auto& [module, said] : {std::pair{path("nowhere/libtexbench_image.so"), std::string("which is not there")},
                                     std::pair{path("broken.so"), std::string("does not load")}}) {
    const std::map<std::string, std::string> env{{"TEXBENCH_IMAGE_MODULE", module}};
    const CommandResult render =
        runTexbench({"render", "--technique", "phong", "--size", "16x16", "--out", path("p.png")}, env);
    EXPECT_EQ(render.exit_code, 1) << render.err;
    EXPECT_EQ(lines(render.err).size(), 1u) << render.err;
    EXPECT_NE(render.err.find(said), std::string::npos) << render.err;
    EXPECT_NE(render.err.find(module), std::string::npos) << "the file is named: " << render.err;
    EXPECT_FALSE(fs::exists(path("p.png")));
    // A run that writes no image is as it was.
    const CommandResult run = runTexbench({"run", "--suite", "quick", "--filter", "^phong:", "--size", "16x16",
                                           "--min-time", "0.01", "--max-time", "0.02", "--quiet", "--out",
                                           path("run-" + std::to_string(said.size()))},
                                          env);
    EXPECT_EQ(run.exit_code, 0) << run.err;
  }
}

// Issue 47: `run --save-images` with a module that cannot serve went on, every config measured
// and then `failed` at its image, exit 0; a FIFO as the module blocked the loader's open() for
// ever, past SIGTERM. Each is refused before anything is measured (nothing written), one line
// naming the file, exit 1; and so is `render` with the FIFO, without drawing.
TEST_F(ImageModule, RunWithSaveImagesRefusesAModuleThatCannotServeBeforeMeasuringAnything) {
  fs::create_directories(path("a-directory"));
  std::ofstream(path("empty.so")).flush();
  ASSERT_EQ(mkfifo(path("fifo.so").c_str(), 0644), 0);
  const std::vector<std::pair<std::string, std::string>> modules{
      {"/nonexistent/lib.so", "which is not there"},
      {path("a-directory"), "is a directory, not a regular file"},
      {path("empty.so"), "does not load"},
      {path("fifo.so"), "is a FIFO, not a regular file"}};
  int i = 0;
  for (const auto& [module, said] : modules) {
    const std::map<std::string, std::string> env{{"TEXBENCH_IMAGE_MODULE", module}};
    const std::string out = path("s" + std::to_string(++i));
    const CommandResult run = runTexbench({"run", "--suite", "quick", "--filter", "^(phong|texture):", "--size", "16x16",
                                           "--min-time", "0.01", "--max-time", "0.02", "--quiet", "--save-images",
                                           "--out", out},
                                          env, 60);
    EXPECT_EQ(run.exit_code, 1) << module << ": " << run.err;
    ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_EQ(run.err.rfind("texbench: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(said), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(module), std::string::npos) << "the file is named: " << run.err;
    EXPECT_FALSE(fs::exists(out)) << "refused before the run directory was made: " << module;
  }
  const CommandResult render = runTexbench({"render", "--technique", "phong", "--size", "16x16", "--out", path("p.png")},
                                           {{"TEXBENCH_IMAGE_MODULE", path("fifo.so")}}, 60);
  EXPECT_EQ(render.exit_code, 1) << render.err;
  EXPECT_EQ(lines(render.err).size(), 1u) << render.err;
  EXPECT_NE(render.err.find("is a FIFO, not a regular file"), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(path("p.png")));
}

}  // namespace texbench::testing
