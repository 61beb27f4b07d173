#include "exporters/bvh.hpp"

#include <cassert>
#include <cmath>

#include "exporters/atomic_file.hpp"
#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

using body::JointName;
using body::Mat3;
using body::SegmentName;
using body::Vec3;

constexpr double kCentimetres = 100.0;
constexpr double kDegrees = 180.0 / body::kPi;
constexpr std::string_view kRotationChannels = "Zrotation Xrotation Yrotation";

std::size_t at(SegmentName s) { return static_cast<std::size_t>(body::index(s)); }
std::size_t at(JointName j) { return static_cast<std::size_t>(body::index(j)); }

Vec3 from_bvh_axes(const Vec3& b) { return {b.z, b.x, b.y}; }

/// A room rotation expressed in BVH axes: P r P^T.
Mat3 rotation_in_bvh_axes(const Mat3& r) {
  Mat3 out;
  for (int c = 0; c < 3; ++c) {
    Vec3 e(0.0);
    e[c] = 1.0;
    out[c] = to_bvh_axes(r * from_bvh_axes(e));
  }
  return out;
}

/// The angle + k * 2pi nearest to `near`.
double unwrap(double angle, double near) {
  const double turn = 2.0 * body::kPi;
  return angle + turn * std::round((near - angle) / turn);
}

void add_node(std::vector<BvhNode>& nodes, const messages::PoseRecord& rest,
              const body::Rooting& tree, JointName joint, int parent, const Vec3& offset) {
  const auto& distal = tree.distal_segments(joint);
  BvhNode node;
  node.name = std::string(body::name(joint));
  node.parent = parent;
  node.joint = joint;
  node.offset = offset;
  if (!distal.empty()) node.segment = distal.front();
  const int self = static_cast<int>(nodes.size());
  nodes.push_back(node);
  auto child_of = [&](SegmentName s, int from) {
    const JointName child = tree.distal_of(s);
    add_node(nodes, rest, tree, child, from, rest.joints[at(child)] - rest.joints[at(joint)]);
  };
  for (std::size_t k = 0; k < distal.size(); ++k) {
    if (k == 0) {
      child_of(distal[k], self);
      continue;
    }
    BvhNode helper;
    helper.name = std::string(body::name(distal[k]));
    helper.parent = self;
    helper.joint = joint;
    helper.segment = distal[k];
    helper.helper = true;
    const int helper_index = static_cast<int>(nodes.size());
    nodes.push_back(helper);
    child_of(distal[k], helper_index);
  }
}

void indent(std::ostream& out, int depth) {
  for (int i = 0; i < depth; ++i) out << '\t';
}

std::string vector_text(const Vec3& v) {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (i > 0) s += ' ';
    append_number(s, v[i], kBvhDecimals);
  }
  return s;
}

/// Writes node `i` and its subtree; returns the index after the subtree.
std::size_t write_node(std::ostream& out, const std::vector<BvhNode>& nodes, std::size_t i,
                       int depth) {
  const BvhNode& n = nodes[i];
  indent(out, depth);
  out << (n.parent < 0 ? "ROOT " : "JOINT ") << n.name << '\n';
  indent(out, depth);
  out << "{\n";
  indent(out, depth + 1);
  out << "OFFSET " << vector_text(to_bvh_axes(n.offset) * kCentimetres) << '\n';
  indent(out, depth + 1);
  if (n.parent < 0) {
    out << "CHANNELS 6 Xposition Yposition Zposition " << kRotationChannels << '\n';
  } else {
    out << "CHANNELS 3 " << kRotationChannels << '\n';
  }
  std::size_t next = i + 1;
  bool has_child = false;
  while (next < nodes.size() && nodes[next].parent == static_cast<int>(i)) {
    next = write_node(out, nodes, next, depth + 1);
    has_child = true;
  }
  if (!has_child) {
    // A leaf joint (head, end of hand or foot) is a JOINT so that its name is kept; BVH wants
    // an End Site below it, here at the joint itself.
    indent(out, depth + 1);
    out << "End Site\n";
    indent(out, depth + 1);
    out << "{\n";
    indent(out, depth + 2);
    out << "OFFSET 0 0 0\n";
    indent(out, depth + 1);
    out << "}\n";
  }
  indent(out, depth);
  out << "}\n";
  return next;
}

}  // namespace

Vec3 to_bvh_axes(const Vec3& room) { return {room.y, room.z, room.x}; }

std::vector<BvhNode> bvh_hierarchy(const messages::PoseRecord& rest) {
  const body::Rooting tree(JointName::center_hip);
  std::vector<BvhNode> nodes;
  nodes.reserve(body::kBodyJointCount + 4);
  add_node(nodes, rest, tree, JointName::center_hip, -1, Vec3(0.0));
  return nodes;
}

Vec3 euler_zxy(const Mat3& r, const Vec3& previous) {
  // r = Rz(a) Rx(b) Ry(c): r(2,1) = sin b, r(0,1) = -sin a cos b, r(1,1) = cos a cos b,
  // r(2,0) = -cos b sin c, r(2,2) = cos b cos c. glm is column-major: r(row, col) = r[col][row].
  auto m = [&](int row, int col) { return r[col][row]; };
  const double cb = std::hypot(m(0, 1), m(1, 1));
  const double b = std::atan2(m(2, 1), cb);
  double a = 0;
  double c = 0;
  if (cb > 1e-12) {
    a = std::atan2(-m(0, 1), m(1, 1));
    c = std::atan2(-m(2, 0), m(2, 2));
  } else {
    // Gimbal lock (b = +-90 degrees): only a +- c is defined; c = 0 (continuity then picks the
    // nearer twin). With c = 0, r(1,0) = sin a and r(0,0) = cos a.
    a = std::atan2(m(1, 0), m(0, 0));
  }
  // The twin solution (a + pi, pi - b, c + pi) gives the same rotation.
  const Vec3 first(unwrap(a, previous.x), unwrap(b, previous.y), unwrap(c, previous.z));
  const Vec3 twin(unwrap(a + body::kPi, previous.x), unwrap(body::kPi - b, previous.y),
                  unwrap(c + body::kPi, previous.z));
  auto distance = [&](const Vec3& v) {
    return std::abs(v.x - previous.x) + std::abs(v.y - previous.y) + std::abs(v.z - previous.z);
  };
  return distance(twin) < distance(first) ? twin : first;
}

BvhWriter::BvhWriter(const messages::PoseRecord& rest, double frame_rate)
    : nodes_(bvh_hierarchy(rest)),
      rest_crosses_(rest.crosses),
      frame_rate_(frame_rate),
      previous_(nodes_.size(), Vec3(0.0)),
      world_(nodes_.size(), Mat3(1.0)) {
  assert(frame_rate > 0);
  line_.reserve(nodes_.size() * 36);
}

void BvhWriter::add(const messages::PoseRecord& pose, std::ostream& motion) {
  // World rotation of each node relative to the rest pose, in room axes: the rotation of the
  // segment it carries, cross_now * transpose(cross_rest); a leaf keeps its parent's.
  line_.clear();
  const Vec3 root = to_bvh_axes(pose.joints[at(JointName::center_hip)]) * kCentimetres;
  line_ += vector_text(root);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const BvhNode& n = nodes_[i];
    const Mat3 parent = n.parent < 0 ? Mat3(1.0) : world_[static_cast<std::size_t>(n.parent)];
    world_[i] = n.segment
                    ? pose.crosses[at(*n.segment)] * glm::transpose(rest_crosses_[at(*n.segment)])
                    : parent;
    const Mat3 local = rotation_in_bvh_axes(glm::transpose(parent) * world_[i]);
    previous_[i] = euler_zxy(local, previous_[i]);
    line_ += ' ';
    line_ += vector_text(Vec3(previous_[i].x, previous_[i].y, previous_[i].z) * kDegrees);
  }
  line_ += '\n';
  motion << line_;
  ++frames_;
}

void BvhWriter::write_head(std::ostream& out, std::size_t frames) const {
  out << "HIERARCHY\n";
  write_node(out, nodes_, 0, 0);
  out << "MOTION\n";
  out << "Frames: " << frames << '\n';
  out << "Frame Time: " << number_text(1.0 / frame_rate_, 9) << '\n';
}

void write_bvh(std::ostream& out, const messages::PoseRecord& rest,
               std::span<const messages::PoseRecord> poses, double frame_rate) {
  BvhWriter writer(rest, frame_rate);
  writer.write_head(out, poses.size());
  for (const messages::PoseRecord& p : poses) writer.add(p, out);
}

Result<void> write_bvh_file(const std::filesystem::path& path, const messages::PoseRecord& rest,
                            std::span<const messages::PoseRecord> poses, double frame_rate) {
  return write_file_atomically(path,
                               [&](std::ostream& out) { write_bvh(out, rest, poses, frame_rate); });
}

std::filesystem::path bvh_path_for(const std::filesystem::path& path, std::string_view figure,
                                   std::size_t figure_count) {
  if (figure_count <= 1) return path;
  std::filesystem::path out = path.parent_path() / path.stem();
  out += ".";
  out += std::string(figure);
  out += path.extension();
  return out;
}

}  // namespace labansim::exporters
