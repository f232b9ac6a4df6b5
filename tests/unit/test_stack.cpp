#include <gtest/gtest.h>

#include "report/stack.hpp"

namespace texbench {

TEST(Stack, RendererShortNameDropsTheDetail) {
  EXPECT_EQ(rendererShortName("llvmpipe (LLVM 15.0.6, 256 bits)"), "llvmpipe");
  EXPECT_EQ(rendererShortName("softpipe"), "softpipe");
  EXPECT_EQ(rendererShortName("NVIDIA H100 PCIe/PCIe/SSE2"), "NVIDIA H100 PCIe");
  EXPECT_EQ(rendererShortName("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.54)"),
            "AMD Radeon RX 7900 XTX");
  EXPECT_EQ(rendererShortName("(odd)"), "(odd)");  // nothing left after the cut: keep it whole
  EXPECT_EQ(rendererShortName(""), "");
}

TEST(Stack, LabelSaysRendererAndBackend) {
  EXPECT_EQ(stackLabel("llvmpipe (LLVM 15.0.6, 256 bits)", "egl"), "llvmpipe (egl)");
  EXPECT_EQ(stackLabel("softpipe", "osmesa"), "softpipe (osmesa)");
}

}  // namespace texbench
