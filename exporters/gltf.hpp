#pragma once
// glTF 2.0 export of a run (issue #18): every figure as a tree of nodes, one per node of the BVH
// hierarchy (exporters/bvh.hpp: the body tree rooted at center_hip, named by joint, with the
// helpers of the branching joints), each segment drawn by a mesh on the node that carries its
// rotation, and one animation of the whole run (the root's translation and every node's
// rotation at every output frame). Metres, Y up, the figure facing +Z as glTF requires: room
// (x, y, z) -> glTF (y, z, x), the BVH's cyclic permutation. docs/outputs.md, "glTF", says
// why nodes rather than a skin and how a reader finds a joint.
//
// Contract: a node's world position at frame k is the joint's room position of record k
// (within float precision, ~1e-7 m); the file passes the Khronos validator with no error and no
// warning (tests/viewer/gltf_test.cpp). Deterministic: the same records give the same bytes.
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "messages/pose_record.hpp"
#include "messages/rational.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

/// One figure of the file.
struct GltfFigure {
  /// The figure's name in the score (its top node's name and every node's extras.figure).
  std::string_view name;
  /// Its standard position (messages::pose_of its BodyDataBase::standard()): the rest pose
  /// whose offsets the nodes keep.
  const messages::PoseRecord* rest = nullptr;
  /// Its step-6 records, one per output frame (the same count and times in every figure).
  std::span<const messages::PoseRecord> poses;
};

/// The two containers of glTF 2.0: `.glb` (binary, one chunk of JSON and one of data) or
/// `.gltf` (JSON, the data embedded as a base64 data URI, so that the file stands alone).
enum class GltfContainer { binary, text };

/// `.gltf` gives text, anything else binary.
GltfContainer gltf_container_for(const std::filesystem::path& path);

/// The whole file for `figures` (at least one, score order); the animation's times are the
/// records' times times `seconds_per_unit`.
void write_gltf(std::ostream& out, std::span<const GltfFigure> figures,
                const messages::Rational& seconds_per_unit, GltfContainer container);
/// The file of a run's results: `figures` a range of every figure's results in score order,
/// each with its `name`, its `standard` data base and its `poses` (network::FigureResult),
/// the container from `path`'s extension.
template <typename Figures>
void write_run_gltf(std::ostream& out, const Figures& figures,
                    const messages::Rational& seconds_per_unit, const std::filesystem::path& path) {
  std::vector<messages::PoseRecord> rests;
  for (const auto& fig : figures) rests.push_back(messages::pose_of(fig.standard, 0));
  std::vector<GltfFigure> gltf;
  std::size_t i = 0;
  for (const auto& fig : figures) gltf.push_back({fig.name, &rests[i++], fig.poses});
  write_gltf(out, gltf, seconds_per_unit, gltf_container_for(path));
}

/// The file at `path`, atomically (atomic_file.hpp), its container from the extension.
Result<void> write_gltf_file(const std::filesystem::path& path,
                             std::span<const GltfFigure> figures,
                             const messages::Rational& seconds_per_unit);

}  // namespace labansim::exporters
