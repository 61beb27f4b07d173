#include "exporters/gltf_buffer.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <limits>

namespace labansim::exporters {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF data is little-endian");

constexpr int kFloat = 5126;  // componentType FLOAT
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

const char* type_name(int components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 3:
      return "VEC3";
    default:
      return "VEC4";
  }
}

void put_u32(std::ostream& out, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.write(b, 4);
}

std::size_t padded(std::size_t n) { return (n + 3) / 4 * 4; }

}  // namespace

int GltfBuffer::add_floats(std::span<const float> values, int components,
                           std::optional<int> target, bool bounds) {
  assert(components == 1 || components == 3 || components == 4);
  assert(!values.empty() && values.size() % static_cast<std::size_t>(components) == 0);
  const std::size_t offset = bytes_.size();  // always a multiple of 4: only floats are added
  bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  nlohmann::ordered_json view = {{"buffer", 0},
                                 {"byteOffset", offset},
                                 {"byteLength", values.size() * sizeof(float)}};
  if (target) view["target"] = *target;
  views_.push_back(std::move(view));
  nlohmann::ordered_json accessor = {{"bufferView", views_.size() - 1},
                                     {"componentType", kFloat},
                                     {"count", values.size() / components},
                                     {"type", type_name(components)}};
  if (bounds) {
    std::vector<float> lo(components, std::numeric_limits<float>::max());
    std::vector<float> hi(components, std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(components);
      lo[c] = std::min(lo[c], values[i]);
      hi[c] = std::max(hi[c], values[i]);
    }
    // The exact float values, widened: the validator compares them with the data.
    accessor["min"] = std::vector<double>(lo.begin(), lo.end());
    accessor["max"] = std::vector<double>(hi.begin(), hi.end());
  }
  accessors_.push_back(std::move(accessor));
  return static_cast<int>(accessors_.size()) - 1;
}

void GltfBuffer::describe(nlohmann::ordered_json& doc, std::optional<std::string> uri) const {
  doc["accessors"] = accessors_;
  doc["bufferViews"] = views_;
  nlohmann::ordered_json buffer = {{"byteLength", bytes_.size()}};
  if (uri) buffer["uri"] = std::move(*uri);
  doc["buffers"] = nlohmann::ordered_json::array({buffer});
}

void write_glb(std::ostream& out, const std::string& json, const std::string& bytes) {
  const std::size_t json_length = padded(json.size());
  const std::size_t bin_length = padded(bytes.size());
  put_u32(out, kGlbMagic);
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + json_length + 8 + bin_length));
  put_u32(out, static_cast<std::uint32_t>(json_length));
  put_u32(out, kJsonChunk);
  out << json << std::string(json_length - json.size(), ' ');
  put_u32(out, static_cast<std::uint32_t>(bin_length));
  put_u32(out, kBinChunk);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out << std::string(bin_length - bytes.size(), '\0');
}

std::string base64_data_uri(std::string_view bytes) {
  namespace it = boost::archive::iterators;
  using Encoder = it::base64_from_binary<it::transform_width<const char*, 6, 8>>;
  std::string out = "data:application/octet-stream;base64,";
  out.append(Encoder(bytes.data()), Encoder(bytes.data() + bytes.size()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

}  // namespace labansim::exporters
