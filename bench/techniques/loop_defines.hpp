#pragma once
// The defines that turn a shader's REPEAT_<LOOP>(body) into each loop form. A shader writes
//   REPEAT_LINEAR(if (marchStep(m)) break;)
// and uses STEPS_LINEAR for the count; the harness defines both:
//   unrolled  REPEAT_LINEAR(B) = do { B B ... B } while (false);  (N copies; break leaves the do)
//   const     REPEAT_LINEAR(B) = for (int i = 0; i < N; ++i) { B }, N a literal
//   uniform   REPEAT_LINEAR(B) = for (int i = 0; i < u_steps_linear; ++i) { B }
//   dynamic   REPEAT_LINEAR(B) = for (int i = 0; i < dynamic_steps_linear; ++i) { B }, the shader
//             computing dynamic_steps_linear from DYNAMIC_MIN_LINEAR and DYNAMIC_MAX_LINEAR
// so every form runs the same body the same number of times.
#include <string>
#include <vector>

#include "techniques/technique.hpp"

namespace texbench {

// `loop` is the name in capitals (LINEAR, BINARY, SHADOW); `count` the steps (for dynamic,
// the maximum; the minimum is max(1, count / 4), LearnOpenGL's 8 of 32).
std::vector<ShaderDefine> loopDefines(const std::string& loop, Form form, int count);

// The uniform a `uniform`-form loop reads: "u_steps_linear" for LINEAR.
std::string loopUniform(const std::string& loop);

}  // namespace texbench
