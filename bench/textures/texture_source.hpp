#pragma once
// What `--texture NAME|PATH` and `--texture-size N` ask for, parsed once, and the height field
// and albedo they give.
#include <string>
#include <string_view>
#include <variant>

#include "core/memory_budget.hpp"
#include "textures/procedural.hpp"

namespace texbench {

inline constexpr int kMinTextureSize = 8;
inline constexpr int kMaxTextureSize = 8192;
inline constexpr int kDefaultTextureSize = 512;

struct TextureSpec {
  std::variant<Procedural, std::string> source = Procedural::bricks;  // built-in or image path
  int size = kDefaultTextureSize;  // procedural textures only; an image keeps its own size

  std::string name() const;
};

// A built-in name (bricks, four-shapes, rock) or a path to an image file. Throws UsageError
// for an unknown name.
TextureSpec parseTextureSpec(std::string_view text);

// A power of two in [kMinTextureSize, kMaxTextureSize], or UsageError naming the range.
void validateTextureSize(int size);

// Generates a procedural texture, or reads an image as a height map: its luminance is the
// height (white = high) and its colours, when it has them, the albedo (grey ones give a grey
// albedo). Throws UsageError for a bad size, a missing, unreadable or corrupt file, or one whose
// pixels would exceed the budget (checked from its header, before reading the pixels).
HeightTexture loadTexture(const TextureSpec& spec, const MemoryBudget& budget = {});

}  // namespace texbench
