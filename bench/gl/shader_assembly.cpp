#include "gl/shader_assembly.hpp"

#include <algorithm>
#include <cstdio>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "gl/shader_log.hpp"

namespace texbench {
namespace {

struct Assembly {
  std::vector<std::string> files;   // source-string numbers, as ShaderSource::files
  std::vector<std::string> active;  // the include chain, for cycle detection
  std::string text;
};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

int fileIndex(Assembly& a, const std::string& name) {
  const auto it = std::find(a.files.begin(), a.files.end(), name);
  if (it != a.files.end()) return static_cast<int>(it - a.files.begin());
  a.files.push_back(name);
  return static_cast<int>(a.files.size()) - 1;
}

void append(Assembly& a, std::string_view path, const std::vector<ShaderDefine>* defines);

// Handles one line; returns false when it was not an #include.
bool include(Assembly& a, std::string_view line, std::string_view from, int from_index, int line_number) {
  const std::string_view t = trimmed(line);
  if (!t.starts_with("#include")) return false;
  const std::size_t open = t.find('"');
  const std::size_t close = open == std::string_view::npos ? open : t.find('"', open + 1);
  if (close == std::string_view::npos) {
    throw UsageError("shaders/" + std::string(from) + ":" + std::to_string(line_number) +
                     ": #include needs a \"path\" relative to shaders/");
  }
  const std::string target(t.substr(open + 1, close - open - 1));
  const std::string name = "shaders/" + target;
  if (std::find(a.active.begin(), a.active.end(), name) != a.active.end()) {
    throw UsageError("shaders/" + std::string(from) + ":" + std::to_string(line_number) +
                     ": #include cycle through " + name);
  }
  if (std::find(a.files.begin(), a.files.end(), name) == a.files.end()) {  // once per stage
    append(a, target, nullptr);
  }
  a.text += lineDirective(from_index, line_number + 1) + "\n";
  return true;
}

void append(Assembly& a, std::string_view path, const std::vector<ShaderDefine>* defines) {
  const std::string name = "shaders/" + std::string(path);
  const std::string_view text = embeddedShader(path);
  const int index = fileIndex(a, name);
  a.active.push_back(name);
  if (index != 0) a.text += lineDirective(index, 1) + "\n";
  int line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (include(a, line, path, index, line_number)) continue;
    a.text.append(line).append("\n");
    if (defines && line_number == 1 && trimmed(line).starts_with("#version")) {
      for (const ShaderDefine& d : *defines) a.text += "#define " + d.name + " " + d.value + "\n";
      a.text += lineDirective(index, 2) + "\n";
    }
  }
  a.active.pop_back();
}

GLenum stageOf(std::string_view path) {
  return embeddedShaderSource(path).stage;
}

}  // namespace

ShaderSource assembleShader(std::string_view path, const std::vector<ShaderDefine>& defines) {
  Assembly a;
  append(a, path, &defines);
  return ShaderSource{stageOf(path), std::move(a.text), std::move(a.files)};
}

std::string sourceHash(const std::vector<ShaderSource>& stages) {
  Fnv1a h;
  for (const ShaderSource& s : stages) {
    h.add(s.text);
    h.addByte(0xFF);  // stage separator
  }
  return h.hex();
}

}  // namespace texbench
