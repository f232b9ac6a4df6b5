#include "compile/vulkan/spirv_bindings.hpp"

#include <cstdint>
#include <map>
#include <unordered_map>

#include "core/errors.hpp"

namespace texbench {
namespace {

// SPIR-V's numbers (the unified specification, "Binary Form").
constexpr std::uint32_t kOpName = 5;
constexpr std::uint32_t kOpTypePointer = 32;
constexpr std::uint32_t kOpVariable = 59;
constexpr std::uint32_t kOpDecorate = 71;
constexpr std::uint32_t kDecorationBinding = 33;
constexpr std::size_t kHeaderWords = 5;
constexpr const char* kDefaultBlock = "gl_DefaultUniformBlock";

// A literal string: UTF-8 bytes packed four to a word, little end first, NUL-terminated.
std::string literal(const std::vector<std::uint32_t>& w, std::size_t at, std::size_t end) {
  std::string s;
  for (std::size_t i = at; i < end; ++i)
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((w[i] >> (8 * b)) & 0xffu);
      if (c == '\0') return s;
      s.push_back(c);
    }
  return s;
}

struct Walk {
  std::unordered_map<std::uint32_t, std::string> names;
  std::unordered_map<std::uint32_t, std::uint32_t> pointee;   // pointer type -> pointed-to type
  std::unordered_map<std::uint32_t, std::uint32_t> var_type;  // variable -> its pointer type
  std::vector<std::size_t> bindings;                          // word index of each Binding's value
  std::vector<std::uint32_t> binding_target;
};

Walk walk(const std::vector<std::uint32_t>& w) {
  Walk out;
  if (w.size() < kHeaderWords) throw ShaderError("SPIR-V of fewer words than its header");
  for (std::size_t i = kHeaderWords; i < w.size();) {
    const std::uint32_t count = w[i] >> 16, op = w[i] & 0xffffu;
    if (count == 0 || i + count > w.size()) throw ShaderError("SPIR-V instruction runs past the end of the module");
    if (op == kOpName && count >= 3) out.names[w[i + 1]] = literal(w, i + 2, i + count);
    if (op == kOpTypePointer && count >= 4) out.pointee[w[i + 1]] = w[i + 3];
    if (op == kOpVariable && count >= 4) out.var_type[w[i + 2]] = w[i + 1];
    if (op == kOpDecorate && count >= 4 && w[i + 2] == kDecorationBinding) {
      out.bindings.push_back(i + 3);
      out.binding_target.push_back(w[i + 1]);
    }
    i += count;
  }
  return out;
}

// What a resource is called: its variable's name, or an unnamed block's type name.
std::string resourceName(const Walk& walk, std::uint32_t id) {
  if (const auto n = walk.names.find(id); n != walk.names.end() && !n->second.empty()) return n->second;
  if (const auto t = walk.var_type.find(id); t != walk.var_type.end())
    if (const auto p = walk.pointee.find(t->second); p != walk.pointee.end())
      if (const auto n = walk.names.find(p->second); n != walk.names.end()) return n->second;
  return "#" + std::to_string(id);
}

}  // namespace

void unifyBindings(std::vector<SpirvStage>& stages) {
  std::map<std::string, std::uint32_t> numbers{{kDefaultBlock, 0}};
  std::uint32_t next = 1;
  for (SpirvStage& stage : stages) {
    const Walk w = walk(stage.words);
    for (std::size_t k = 0; k < w.bindings.size(); ++k) {
      const std::string name = resourceName(w, w.binding_target[k]);
      auto [it, fresh] = numbers.try_emplace(name, next);
      if (fresh) ++next;
      stage.words[w.bindings[k]] = it->second;
    }
  }
}

}  // namespace texbench
