#pragma once
// Puts file names back into driver compile logs. GLSL's #line names a source by number only,
// so the assembled source carries a table: number i is files[i]. Drivers print the location
// differently; each form below is rewritten to "file:line[:column]: message".
//   Mesa      0:12(5): error: ...
//   NVIDIA    0(12) : error C1008: ...
//   AMD/Intel ERROR: 0:12: ...
// The source number alone is not enough: Mesa 22 reports some errors (in expressions) under
// source 0 whatever the #line said. So assembled sources also number the lines of file i from
// i * kFileLineStride + 1 (lineDirective below), and a reported line says its file by itself.
#include <span>
#include <string>
#include <string_view>

namespace texbench {

inline constexpr int kFileLineStride = 100000;  // no shader file comes near 100000 lines

// The #line directive that makes the next line `line` (1-based) of files[file_index].
std::string lineDirective(int file_index, int line);

std::string annotateShaderLog(std::string_view log, std::span<const std::string> files);

}  // namespace texbench
