#include "geometry/obj_validate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace texbench {
namespace {

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

struct Problem {
  const std::string& path;
  long line;
  [[noreturn]] void operator()(const std::string& what) const {
    throw UsageError(path + ":" + std::to_string(line) + ": " + what);
  }
};

double number(std::string_view token, const Problem& fail) {
  // strtod accepts nan and inf, so they can be named as such rather than as garbage.
  const std::string s(token);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || s.empty()) fail(quoteValue(s) + " is not a number");
  if (!std::isfinite(v)) fail("coordinate " + quoteValue(s) + " is not finite (NaN or infinity)");
  // Meshes are single precision: 1e39 is finite as a double and infinite as a float.
  if (!std::isfinite(static_cast<float>(v))) fail("coordinate " + quoteValue(s) + " is beyond single precision (about 3.4e38)");
  return v;
}

// One OBJ index (1-based, or negative = relative to the end); returns whether it was present.
bool index(std::string_view part, long count, const char* what, const Problem& fail) {
  if (part.empty()) return false;
  long v = 0;
  const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
  if (ec != std::errc() || ptr != part.data() + part.size())
    fail(quoteValue(part) + " is not an index");
  if (v == 0) fail(std::string(what) + " index 0 (OBJ indices start at 1)");
  const long resolved = v > 0 ? v : count + v + 1;
  if (resolved < 1 || resolved > count) {
    fail(std::string(what) + " index " + std::to_string(v) + " is out of range (" + std::to_string(count) +
         " defined so far)");
  }
  return true;
}

void corner(std::string_view token, const ObjStatistics& s, const Problem& fail) {
  const std::size_t a = token.find('/');
  const std::size_t b = a == std::string_view::npos ? a : token.find('/', a + 1);
  const std::string_view v = token.substr(0, a);
  if (!index(v, s.positions, "vertex", fail))
    fail("face corner " + quoteValue(token) + " has no vertex index");
  if (a == std::string_view::npos) return;
  // "v/" and "v//" name an index and then give none: tinyobjloader would read the next
  // corner's number as it (its atoi skips the space), so they are refused here. "v//n" (no
  // texture coordinate) is the one corner with an empty field.
  const bool texcoord = index(token.substr(a + 1, b == std::string_view::npos ? std::string_view::npos : b - a - 1),
                              s.texcoords, "texture coordinate", fail);
  if (b == std::string_view::npos) {
    if (!texcoord) fail("face corner " + quoteValue(token) + " ends in '/' with no texture coordinate index");
    return;
  }
  if (!index(token.substr(b + 1), s.normals, "normal", fail))
    fail("face corner " + quoteValue(token) + " ends in '/' with no normal index");
}

}  // namespace

ObjStatistics validateObj(const std::string& path, const std::string& text) {
  ObjStatistics s;
  long line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const Problem fail{path, line_number};
    const bool binary = std::any_of(line.begin(), line.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u < 0x20 && c != '\t' && c != '\f' && c != '\v';
    });
    if (binary) fail("binary data: this is not an OBJ text file");
    const auto t = tokens(line);
    if (t.empty() || t[0].front() == '#') continue;
    const std::string_view key = t[0];
    if (key == "v" || key == "vn" || key == "vt") {
      // v: x y z [w], or x y z r g b; vn: x y z; vt: u [v [w]].
      const std::size_t least = key == "vt" ? 1 : 3, most = key == "v" ? 7 : 3, given = t.size() - 1;
      if (given < least || given > most) {
        const std::string range = least == most ? std::to_string(least) : std::to_string(least) + " to " + std::to_string(most);
        fail("'" + std::string(key) + "' takes " + range + " numbers; this line has " + std::to_string(given));
      }
      for (std::size_t i = 1; i < t.size(); ++i) number(t[i], fail);
      (key == "v" ? s.positions : key == "vn" ? s.normals : s.texcoords)++;
    } else if (key == "f") {
      if (t.size() < 4) fail("a face needs at least three corners");
      for (std::size_t i = 1; i < t.size(); ++i) corner(t[i], s, fail);
      ++s.faces;
    } else if (key != "o" && key != "g" && key != "s" && key != "usemtl" && key != "mtllib" && key != "l" &&
               key != "p" && key != "vp") {
      fail("unknown statement " + quoteValue(key));
    }
  }
  if (s.faces == 0) throw UsageError(path + ": has no faces; is it an OBJ mesh?");
  return s;
}

}  // namespace texbench
