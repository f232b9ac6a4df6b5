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
  const ShaderFiles* own = nullptr;  // null: every name is shaders/<name>, embedded
  std::vector<std::string> files;    // source-string numbers, as ShaderSource::files
  std::vector<std::string> active;   // the include chain, for cycle detection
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

struct Resolved {
  std::string name;  // as diagnostics and #line file names show it
  std::string_view text;
};

// `common/` is texbench's in every technique; any other name is the technique's own file.
// `where` says who asked ("shaders/x.frag:3: "), for the message when nothing answers.
Resolved resolve(const Assembly& a, std::string_view path, const std::string& where) {
  // A technique read with another shaders/ tree (--shaders) carries that tree's common/ too,
  // and a piece it lacks is missing from that tree, not from texbench.
  if (a.own && path.starts_with("common/")) {
    const std::string label = a.own->common_label.empty() ? "shaders/common/" : a.own->common_label;
    if (const auto it = a.own->files.find(path); it != a.own->files.end())
      return {label + std::string(path.substr(7)), it->second};
    if (!a.own->common_label.empty()) {
      const std::string_view rest = path.substr(7);
      if (std::count(rest.begin(), rest.end(), '/') > kMaxShaderFolderDepth)
        throw UsageError(where + "'" + std::string(path) + "' is nested deeper than the " +
                         std::to_string(kMaxShaderFolderDepth) + " folders texbench reads of " + label + "; move it nearer the top");
      throw UsageError(where + "no file '" + std::string(rest) + "' in " + label);
    }
  }
  if (!a.own || path.starts_with("common/")) {
    try {
      return {"shaders/" + std::string(path), embeddedShader(path)};
    } catch (const UsageError& e) {
      throw UsageError(where + e.what());  // who asked, before what is missing
    }
  }
  if (const std::string why = badFileName(path); !why.empty()) throw UsageError(where + why);
  const auto it = a.own->files.find(path);
  if (it == a.own->files.end()) {
    if (std::count(path.begin(), path.end(), '/') > kMaxShaderFolderDepth)
      throw UsageError(where + "'" + std::string(path) + "' is nested deeper than the " +
                       std::to_string(kMaxShaderFolderDepth) + " folders texbench reads of " + a.own->label +
                       "; move it nearer the top");
    throw UsageError(where + "no file '" + std::string(path) + "' in " + a.own->label +
                     " (and only common/... names texbench's shared pieces)");
  }
  return {a.own->label + std::string(path), it->second};
}

void append(Assembly& a, std::string_view path, const std::string& where, const std::vector<ShaderDefine>* defines);

// A stage's first line: texbench's defines go after the #version line, which GLSL wants first (a
// stage that starts otherwise, with a comment or a byte-order mark, would silently lose them),
// and the version is one of desktop GLSL's from 3.30 (a GLSL ES "100" or a "9999" would be left
// to the driver, which blames the first file it reads after the line).
void checkVersionLine(const std::string& name, std::string_view line) {
  if (!line.starts_with("#version"))
    throw UsageError(name + ":1: a stage's first line must be its #version (texbench puts its defines after it)");
  if (glslVersionOf(line) == 0)
    throw UsageError(name + ":1: " + quoteValue(line, 60) +
                     " is not a desktop GLSL version texbench runs: #version 330, 400, 410, 420, 430, 440, 450 or "
                     "460, then core or compatibility");
}

// Handles one line; returns false when it was not an #include.
bool include(Assembly& a, std::string_view line, const std::string& from, int from_index, int line_number) {
  const std::string_view t = trimmed(line);
  if (!t.starts_with("#include")) return false;
  const std::string where = from + ":" + std::to_string(line_number) + ": ";
  const std::size_t open = t.find('"');
  const std::size_t close = open == std::string_view::npos ? open : t.find('"', open + 1);
  if (close == std::string_view::npos) {
    throw UsageError(where + "#include needs a \"path\": common/... or a file of the technique's own");
  }
  // After the name, a comment at most: GLSL's #include takes one name, and text after it would
  // be dropped here unread.
  const std::string_view rest = trimmed(t.substr(close + 1));
  if (!rest.empty() && !rest.starts_with("//"))
    throw UsageError(where + "#include takes one \"path\" and nothing after it; " + quoteValue(rest) + " follows");
  const std::string target(t.substr(open + 1, close - open - 1));
  const Resolved r = resolve(a, target, where);
  if (std::find(a.active.begin(), a.active.end(), r.name) != a.active.end()) {
    throw UsageError(where + "#include cycle through " + r.name);
  }
  if (std::find(a.files.begin(), a.files.end(), r.name) == a.files.end()) {  // once per stage
    append(a, target, where, nullptr);
  }
  a.text += lineDirective(from_index, line_number + 1) + "\n";
  return true;
}

void append(Assembly& a, std::string_view path, const std::string& where, const std::vector<ShaderDefine>* defines) {
  const Resolved r = resolve(a, path, where);
  const int index = fileIndex(a, r.name);
  a.active.push_back(r.name);
  if (index != 0) a.text += lineDirective(index, 1) + "\n";
  int line_number = 0;
  std::size_t pos = 0;
  const std::string_view text = r.text;
  if (defines && text.empty()) checkVersionLine(r.name, "");  // an empty stage has no #version line either
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    // texbench's defines go after the #version line, which GLSL wants first: a stage that starts
    // otherwise (a comment, a byte-order mark) would silently lose them.
    if (defines && line_number == 1) checkVersionLine(r.name, trimmed(line));
    if (include(a, line, r.name, index, line_number)) continue;
    a.text.append(line).append("\n");
    if (defines && line_number == 1) {
      for (const ShaderDefine& d : *defines) a.text += "#define " + d.name + " " + d.value + "\n";
      a.text += lineDirective(index, 2) + "\n";
    }
  }
  a.active.pop_back();
}

}  // namespace

int glslVersionOf(std::string_view line) {
  std::string_view rest = trimmed(line);
  if (!rest.starts_with("#version")) return 0;
  rest = trimmed(rest.substr(8));
  const std::size_t space = rest.find_first_of(" \t");
  const std::string_view number = rest.substr(0, space);
  const std::string_view profile = space == std::string_view::npos ? std::string_view() : trimmed(rest.substr(space));
  constexpr std::string_view kVersions[] = {"330", "400", "410", "420", "430", "440", "450", "460"};
  if (std::find(std::begin(kVersions), std::end(kVersions), number) == std::end(kVersions)) return 0;
  if (!profile.empty() && profile != "core" && profile != "compatibility") return 0;
  return (number[0] - '0') * 100 + (number[1] - '0') * 10;
}

std::string badFileName(std::string_view name) {
  const std::string quoted = "'" + std::string(name) + "'";
  if (name.empty()) return "an empty file name";
  if (std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    return "a file name with a control character; use plain names";
  if (name.front() == '/') return quoted + " is an absolute path; name a file inside the technique's folder";
  if (name.find('\\') != std::string_view::npos) return quoted + " has a backslash; use forward slashes";
  std::size_t pos = 0;
  while (pos <= name.size()) {
    std::size_t end = name.find('/', pos);
    if (end == std::string_view::npos) end = name.size();
    const std::string_view part = name.substr(pos, end - pos);
    if (part.empty() || part == "." || part == "..")
      return quoted + " leaves or loops in the folder ('.', '..' or '//'); name a file inside the technique's folder";
    pos = end + 1;
  }
  return {};
}

ShaderSource assembleShader(const ShaderFiles* own, std::string_view path, const std::vector<ShaderDefine>& defines) {
  Assembly a;
  a.own = own;
  append(a, path, "", &defines);
  const GLenum stage = stageOfName(path);
  if (stage == 0)
    throw UsageError("shader '" + std::string(path) + "' has no stage extension (.vert .tesc .tese .geom .frag .comp)");
  return ShaderSource{stage, std::move(a.text), std::move(a.files)};
}

std::string_view dialectName(GlslDialect dialect) {
  switch (dialect) {
    case GlslDialect::desktop: return "desktop";
    case GlslDialect::es300: return "300 es";
    case GlslDialect::es310: return "310 es";
  }
  return "unknown";
}

GlslDialect parseDialect(std::string_view text) {
  if (text == "desktop") return GlslDialect::desktop;
  if (text == "es300") return GlslDialect::es300;
  if (text == "es310") return GlslDialect::es310;
  throw UsageError("unknown --dialect " + quoteValue(text) + "; use desktop, es310 or es300");
}

GlslDialect glslDialectOf(const GlCapabilities& caps) {
  if (!caps.gles) return GlslDialect::desktop;
  return caps.context_version >= GlVersion{3, 1} ? GlslDialect::es310 : GlslDialect::es300;
}

std::string inDialect(std::string text, GlslDialect dialect, bool tessellated) {
  if (dialect == GlslDialect::desktop) return text;
  const std::size_t eol = text.find('\n');
  const std::string_view version = tessellated ? "320 es" : dialectName(dialect);
  // A desktop stage's first line is its #version (checkVersionLine made sure); GLSL ES has no
  // default precision for floats in a fragment stage, and the others are made the same.
  return "#version " + std::string(version) +
         "\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n#define TEXBENCH_GLES 1\n" +
         (eol == std::string::npos ? std::string() : text.substr(eol + 1));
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
