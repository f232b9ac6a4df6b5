#pragma once
// --size as every command that draws a frame takes it (run, ab, render, compile): one parser, one
// bound, refused where the flag is read, before anything starts. A driver allows at most its
// GL_MAX_RENDERBUFFER_SIZE, which only its context knows: checked again there
// (gl/offscreen_target.cpp), for the drivers whose limit is lower than this one.
#include <string_view>
#include <utility>

namespace texbench {

// The largest side any driver texbench meets allows (NVIDIA's GL_MAX_RENDERBUFFER_SIZE; Mesa's
// drivers, llvmpipe and every compile target among them, allow 16384 at most). Above it a size
// can never be drawn anywhere: 99999x99999 made every config of `compile` a failed row (issue 47).
inline constexpr int kMaxFrameSide = 32768;

// "512x512": WIDTHxHEIGHT in whole pixels, each within 1..kMaxFrameSide. Throws UsageError, one
// line naming --size, the value and the bound.
std::pair<int, int> parseFrameSize(std::string_view text);

}  // namespace texbench
