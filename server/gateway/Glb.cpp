#include "server/gateway/Glb.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

namespace velos::gateway {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;

void append_u32(std::string& out, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

}  // namespace

std::string write_glb(const std::vector<render::Vertex>& vertices) {
  const std::size_t n = vertices.size();
  const std::size_t attribute_bytes = n * 3 * sizeof(float);
  std::string bin(3 * attribute_bytes, '\0');
  float lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<float>::max());
  std::fill(hi, hi + 3, std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < n; ++i) {
    const render::Vertex& v = vertices[i];
    std::memcpy(bin.data() + i * 12, v.position, 12);
    std::memcpy(bin.data() + attribute_bytes + i * 12, v.normal, 12);
    std::memcpy(bin.data() + 2 * attribute_bytes + i * 12, v.colour, 12);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v.position[k]);
      hi[k] = std::max(hi[k], v.position[k]);
    }
  }
  if (n == 0) std::fill(lo, lo + 3, 0.0f), std::fill(hi, hi + 3, 0.0f);

  using nlohmann::json;
  json views = json::array(), accessors = json::array();
  for (int k = 0; k < 3; ++k) {
    views.push_back({{"buffer", 0}, {"byteOffset", k * attribute_bytes}, {"byteLength", attribute_bytes}, {"target", kArrayBuffer}});
    json a = {{"bufferView", k}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}};
    if (k == 0) a["min"] = {lo[0], lo[1], lo[2]}, a["max"] = {hi[0], hi[1], hi[2]};
    accessors.push_back(a);
  }
  const json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "velos-gateway"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"name", "ship"}}}},
      {"meshes", {{{"name", "decks"}, {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"COLOR_0", 2}}}, {"mode", 4}}}}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.size()}}}},
  };
  std::string text = doc.dump();
  while (text.size() % 4) text.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');

  std::string out;
  out.reserve(12 + 8 + text.size() + 8 + bin.size());
  append_u32(out, kMagic);
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  append_u32(out, static_cast<std::uint32_t>(text.size()));
  append_u32(out, kJsonChunk);
  out += text;
  append_u32(out, static_cast<std::uint32_t>(bin.size()));
  append_u32(out, kBinChunk);
  out += bin;
  return out;
}

}  // namespace velos::gateway
