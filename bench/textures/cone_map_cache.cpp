#include "textures/cone_map_cache.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.hpp"
#include "core/fnv_hash.hpp"
#include "textures/cone_map.hpp"

namespace texbench {
namespace {

// Bumped whenever the stored layout or the map's meaning changes, so old files never match.
constexpr const char* kFormat = "texbench-cone-map 1";

std::string header(const FloatImage& map) {
  return std::string(kFormat) + " " + std::to_string(map.width) + " " + std::to_string(map.height) + " " +
         std::to_string(map.channels) + "\n";
}

// The stored map, or an empty image when the file is missing or is not one whole map of the
// size and format the height field implies (two channels, the height field's size).
FloatImage readStored(const std::string& path, const FloatImage& height) {
  FloatImage map(height.width, height.height, 2);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string head = header(map);
  const std::size_t bytes = map.data.size() * sizeof(float);
  if (text.size() != head.size() + bytes || text.compare(0, head.size(), head) != 0) return {};
  std::memcpy(map.data.data(), text.data() + head.size(), bytes);
  return map;
}

}  // namespace

std::string coneMapCachePath(const FloatImage& height, const std::string& dir) {
  Fnv1a h;
  h.add(kFormat);
  h.add(header(height));
  h.add(std::string_view(reinterpret_cast<const char*>(height.data.data()), height.data.size() * sizeof(float)));
  return (std::filesystem::path(dir) / ("cone-" + h.hex() + ".bin")).string();
}

FloatImage cachedConeMap(const FloatImage& height, const std::string& dir) {
  const std::string path = coneMapCachePath(height, dir);
  if (FloatImage stored = readStored(path, height); !stored.data.empty()) return stored;
  FloatImage map = relaxedConeMap(height);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);  // a failure shows as the write's
  writeFileAtomically(path, header(map) + std::string(reinterpret_cast<const char*>(map.data.data()),
                                                      map.data.size() * sizeof(float)));
  return map;
}

}  // namespace texbench
