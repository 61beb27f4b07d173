#pragma once
// BVH motion capture files (issue #4) that real tools read (three.js BVHLoader, Blender):
// the body tree rooted at center_hip with the joint names of body/skeleton.hpp, Y up, the
// figure facing +Z, centimetres; room (x, y, z) -> BVH (y, z, x). One file per figure.
//
// A BVH joint has one rotation for all its children. Where the body tree branches
// (center_hip: pelvis and the two pelvic links; center_shoulder: cervical and the two sternal
// links) the joint's own node carries its first distal segment (SegmentName order: pelvis,
// cervical) and every other distal segment gets a zero-offset helper joint named after the
// segment (left_pelvic_link, ...), carrying that segment's rotation. So every named joint's
// position is reproduced exactly whatever the segments do (the links are rigid with pelvis
// and thorax in the body data base today; the file does not rely on it). docs/outputs.md,
// "BVH", has the whole derivation.
#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "exporters/records.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

/// Decimal places of centimetres and degrees in the file (1e-8 m, 2e-8 rad).
inline constexpr int kBvhDecimals = 6;

/// One node of the BVH hierarchy, in file order (depth-first preorder, root first).
struct BvhNode {
  /// A joint name, or for a helper the name of the segment it carries.
  std::string name;
  /// Index of the parent node; -1 for the root.
  int parent = -1;
  /// The body joint at the node's location.
  body::JointName joint = body::JointName::center_hip;
  /// The segment whose rotation the node carries; nullopt for a leaf joint (head, ends of hands
  /// and feet), whose rotation channels stay zero.
  std::optional<body::SegmentName> segment;
  /// Offset from the parent node in room metres at the rest pose (zero for root and helpers).
  body::Vec3 offset{0.0};
  /// True for the zero-offset helper of a branching joint.
  bool helper = false;
};

/// The hierarchy for a figure whose rest pose (the standard position) is `rest`.
std::vector<BvhNode> bvh_hierarchy(const messages::PoseRecord& rest);

/// Room vector -> BVH axes: (x, y, z) -> (y, z, x); lengths unchanged (metres).
body::Vec3 to_bvh_axes(const body::Vec3& room);
/// Euler angles (radians) of a rotation for the channel order Zrotation Xrotation Yrotation,
/// i.e. r = Rz(z) * Rx(x) * Ry(y); returned as (z, x, y). Of the two solutions, the one nearest
/// `previous` (each angle unwrapped by whole turns toward it).
body::Vec3 euler_zxy(const body::Mat3& r, const body::Vec3& previous = body::Vec3(0.0));

/// Writes one figure's motion lines as the simulation produces the frames, and the file's head
/// (HIERARCHY, MOTION, Frames, Frame Time), which needs the frame count, when they are known.
class BvhWriter {
 public:
  /// `rest`: the figure's standard position (messages::pose_of its BodyDataBase::standard()).
  /// `frame_rate`: output frames per second (Frame Time = 1 / rate).
  BvhWriter(const messages::PoseRecord& rest, double frame_rate);

  /// Writes the motion line of one frame of the figure (the pose, not the rest) to `motion`.
  void add(const messages::PoseRecord& pose, std::ostream& motion);
  std::size_t frame_count() const { return frames_; }
  const std::vector<BvhNode>& hierarchy() const { return nodes_; }
  /// The head of a file of `frames` motion lines: HIERARCHY, MOTION, Frames, Frame Time.
  void write_head(std::ostream& out, std::size_t frames) const;

 private:
  std::vector<BvhNode> nodes_;
  std::array<body::Mat3, body::kBodySegmentCount> rest_crosses_{};
  double frame_rate_;
  /// Per node the previous frame's Euler angles (radians), for continuous curves.
  std::vector<body::Vec3> previous_;
  std::vector<body::Mat3> world_;  // per node, the frame's world rotation (scratch)
  std::string line_;               // the frame's motion line (scratch)
  std::size_t frames_ = 0;
};

/// One figure's file: its rest pose, then one motion line per record of `poses`.
void write_bvh(std::ostream& out, const messages::PoseRecord& rest,
               std::span<const messages::PoseRecord> poses, double frame_rate);
Result<void> write_bvh_file(const std::filesystem::path& path, const messages::PoseRecord& rest,
                            std::span<const messages::PoseRecord> poses, double frame_rate);
/// One file per figure: `path` itself for a score of one figure, else `<stem>.<figure><ext>`
/// beside it (out/walk.bvh -> out/walk.dancer.bvh).
std::filesystem::path bvh_path_for(const std::filesystem::path& path, std::string_view figure,
                                   std::size_t figure_count);

}  // namespace labansim::exporters
