// Every bad input: one line on stderr naming what failed and what to try, exit 2, no crash.
#include <gtest/gtest.h>

#include "run_command.hpp"

namespace texbench::testing {
namespace {

void expectOneLineError(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_EQ(err[0].rfind("texbench: ", 0), 0u) << err[0];
  EXPECT_NE(err[0].find(needle), std::string::npos) << err[0];
}

}  // namespace

TEST(CliErrors, UnknownBackend) {
  expectOneLineError(runTexbench({"info", "--backend", "vulkan"}), "unknown backend 'vulkan'");
}

TEST(CliErrors, UnknownFlag) {
  expectOneLineError(runTexbench({"info", "--frobnicate"}), "--frobnicate");
}

TEST(CliErrors, UnknownCommand) {
  expectOneLineError(runTexbench({"benchmark"}), "unknown command 'benchmark'");
}

TEST(CliErrors, NoCommand) {
  expectOneLineError(runTexbench({}), "--help");
}

TEST(CliErrors, DeviceOutOfRange) {
  expectOneLineError(runTexbench({"info", "--device", "7"}), "--device 7 is out of range");
  expectOneLineError(runTexbench({"info", "--backend", "osmesa", "--device", "1"}), "OSMesa has one device");
}

TEST(CliErrors, DeviceNotANumber) {
  expectOneLineError(runTexbench({"info", "--device", "gpu"}), "--device");
}

TEST(CliErrors, NegativeDevice) {
  expectOneLineError(runTexbench({"info", "--device", "-3"}), "negative");
}

TEST(CliErrors, EglUnavailableSuggestsOsmesa) {
  // With no vendor library glvnd has no EGL implementation to offer: no devices at all.
  expectOneLineError(runTexbench({"info"}, {{"__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent.json"}}),
                     "--backend osmesa");
}

TEST(CliErrors, ContextThatCannotBeMade) {
  // Mesa refuses every core version when asked to cap at 3.1, below texbench's 3.3 floor.
  expectOneLineError(runTexbench({"info", "--backend", "osmesa"}, {{"MESA_GL_VERSION_OVERRIDE", "3.1"}}),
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

}  // namespace texbench::testing
