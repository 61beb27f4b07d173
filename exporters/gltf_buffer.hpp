#pragma once
// The binary side of a glTF 2.0 file (exporters/gltf.hpp): one buffer of little-endian floats,
// a buffer view and an accessor per array, and the two containers (GLB; JSON with the buffer
// as a base64 data URI). Keeps the glTF rules the validator checks: every view 4-byte
// aligned, accessors' min/max the exact float values they bound, GLB chunks padded (JSON with
// spaces, data with zeros).
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace labansim::exporters {

/// glTF bufferView targets.
inline constexpr int kGltfArrayBuffer = 34962;

class GltfBuffer {
 public:
  /// Appends `values` (float32, `components` per element: 1, 3 or 4, glTF type SCALAR, VEC3
  /// or VEC4) as a view of its own and an accessor of it; returns the accessor's index.
  /// `target`: the view's target (vertex data), none for animation data. `bounds`: write the
  /// accessor's min and max (required for POSITION and animation inputs).
  int add_floats(std::span<const float> values, int components, std::optional<int> target,
                 bool bounds);

  /// The document's "accessors", "bufferViews" and "buffers" (the last with `uri` when given).
  void describe(nlohmann::ordered_json& doc, std::optional<std::string> uri) const;
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
  nlohmann::ordered_json accessors_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json views_ = nlohmann::ordered_json::array();
};

/// A GLB file: 12-byte header, the JSON chunk, the binary chunk.
void write_glb(std::ostream& out, const std::string& json, const std::string& bytes);
/// `data:application/octet-stream;base64,...` of `bytes` (Boost.Archive's base64 iterators).
std::string base64_data_uri(std::string_view bytes);

}  // namespace labansim::exporters
