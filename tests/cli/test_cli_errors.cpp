// Every bad input: one line on stderr naming what failed and what to try, exit 2, no crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"

namespace texbench::testing {
TEST(CliErrors, UnknownBackend) {
  expectUsageError(runTexbench({"info", "--backend", "vulkan"}), "unknown backend 'vulkan'");
}

TEST(CliErrors, UnknownFlag) {
  expectUsageError(runTexbench({"info", "--frobnicate"}), "--frobnicate");
}

TEST(CliErrors, UnknownCommand) {
  expectUsageError(runTexbench({"benchmark"}), "unknown command 'benchmark'");
}

TEST(CliErrors, NoCommand) {
  expectUsageError(runTexbench({}), "--help");
}

TEST(CliErrors, DeviceOutOfRange) {
  expectUsageError(runTexbench({"info", "--device", "7"}), "--device 7 is out of range");
  expectUsageError(runTexbench({"info", "--backend", "osmesa", "--device", "1"}), "OSMesa has one device");
}

TEST(CliErrors, DeviceNotANumber) {
  expectUsageError(runTexbench({"info", "--device", "gpu"}), "--device");
}

TEST(CliErrors, NegativeDevice) {
  expectUsageError(runTexbench({"info", "--device", "-3"}), "negative");
}

TEST(CliErrors, EglUnavailableSuggestsOsmesa) {
  // With no vendor library glvnd has no EGL implementation to offer: no devices at all.
  expectUsageError(runTexbench({"info"}, {{"__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent.json"}}),
                   "--backend osmesa");
}

TEST(CliErrors, ContextThatCannotBeMade) {
  // Mesa refuses every core version when asked to cap at 3.1, below texbench's 3.3 floor.
  expectUsageError(runTexbench({"info", "--backend", "osmesa"}, {{"MESA_GL_VERSION_OVERRIDE", "3.1"}}),
                   "3.3");
}

TEST(Cli, HelpAndVersionExitZero) {
  const CommandResult help = runTexbench({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("info"), std::string::npos);
  const CommandResult version = runTexbench({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("texbench "), std::string::npos);
}

TEST(SuiteErrors, ATypoInASuiteFieldIsRefusedBeforeAnythingIsWritten) {
  const std::string suite = "/tmp/texbench-typo.suite", out = "/tmp/texbench-typo-out";
  std::filesystem::remove_all(out);
  std::ofstream(suite) << "phong:view=45\nphong:mesh=plnae:view=45\n";
  expectUsageError(runTexbench({"run", "--suite", suite, "--out", out}), suite + ":2: unknown mesh 'plnae'");
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written for a refused suite";
  std::filesystem::remove(suite);
}

}  // namespace texbench::testing
