#include "exporters/gltf.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "exporters/atomic_file.hpp"
#include "exporters/bvh.hpp"
#include "exporters/gltf_buffer.hpp"

namespace labansim::exporters {
namespace {

using body::Mat3;
using body::Vec3;
using Json = nlohmann::ordered_json;

/// Segments shorter than this get no mesh (a degenerate shape is a validator warning).
constexpr double kShortestDrawn = 1e-4;
/// The figures' colours, in score order, repeating (linear RGB).
constexpr std::array<std::array<double, 3>, 4> kColours{
    {{0.80, 0.36, 0.12}, {0.12, 0.42, 0.80}, {0.20, 0.62, 0.25}, {0.62, 0.22, 0.62}}};

Vec3 to_gltf(const Vec3& room) { return to_bvh_axes(room); }

/// A room rotation expressed in glTF axes: P r P^T (P the room -> glTF permutation).
Mat3 in_gltf_axes(const Mat3& r) {
  Mat3 out;
  for (int c = 0; c < 3; ++c) {
    Vec3 e(0.0);
    e[c] = 1.0;
    out[c] = to_gltf(r * Vec3(e.z, e.x, e.y));
  }
  return out;
}

std::size_t at(body::SegmentName s) { return static_cast<std::size_t>(body::index(s)); }

/// Every node's world rotation at `pose` relative to `rest` (room axes): the segment it
/// carries, R = cross_now * transpose(cross_rest); a leaf turns with its parent.
std::vector<Mat3> world_rotations(const std::vector<BvhNode>& nodes,
                                  const messages::PoseRecord& rest,
                                  const messages::PoseRecord& pose) {
  std::vector<Mat3> w(nodes.size(), Mat3(1.0));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    if (n.segment) {
      w[i] = pose.crosses[at(*n.segment)] * glm::transpose(rest.crosses[at(*n.segment)]);
    } else if (n.parent >= 0) {
      w[i] = w[static_cast<std::size_t>(n.parent)];
    }
  }
  return w;
}

/// A bone-shaped solid from the origin to `d` (glTF axes): two tips and a square waist at a
/// sixth of its length, eight flat faces wound counter-clockwise seen from outside.
void bone_shape(const Vec3& d, std::vector<float>& positions, std::vector<float>& normals) {
  const double length = glm::length(d);
  const Vec3 axis = d / length;
  const Vec3 helper = std::abs(axis.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 u = glm::normalize(glm::cross(axis, helper));
  const Vec3 v = glm::cross(axis, u);
  const double radius = std::clamp(0.12 * length, 0.004, 0.03);
  const Vec3 waist = axis * (length / 6.0);
  std::array<Vec3, 4> ring{waist + u * radius, waist + v * radius, waist - u * radius,
                           waist - v * radius};
  auto face = [&](Vec3 a, Vec3 b, Vec3 c) {
    Vec3 n = glm::normalize(glm::cross(b - a, c - a));
    if (glm::dot(n, (a + b + c) / 3.0 - waist) < 0) {
      std::swap(b, c);
      n = -n;
    }
    for (const Vec3& p : {a, b, c}) {
      for (int k = 0; k < 3; ++k) {
        positions.push_back(static_cast<float>(p[k]));
        normals.push_back(static_cast<float>(n[k]));
      }
    }
  };
  for (std::size_t k = 0; k < ring.size(); ++k) {
    face(Vec3(0.0), ring[k], ring[(k + 1) % ring.size()]);
    face(d, ring[(k + 1) % ring.size()], ring[k]);
  }
}

/// The vector a node's mesh spans: to its child along its segment (the child that is no
/// helper), nullopt for a leaf or a segment too short to draw.
std::optional<Vec3> drawn_span(const std::vector<BvhNode>& nodes, std::size_t i) {
  if (!nodes[i].segment) return std::nullopt;
  for (std::size_t j = i + 1; j < nodes.size(); ++j) {
    if (nodes[j].parent == static_cast<int>(i) && !nodes[j].helper) {
      if (glm::length(nodes[j].offset) < kShortestDrawn) return std::nullopt;
      return to_gltf(nodes[j].offset);
    }
  }
  return std::nullopt;
}

Json vec_json(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

/// glTF's (x, y, z, w), the sign continuous with `previous`.
glm::dquat quaternion(const Mat3& r, const glm::dquat& previous) {
  glm::dquat q = glm::normalize(glm::quat_cast(r));
  if (glm::dot(q, previous) < 0) q = -q;
  return q;
}

void push(std::vector<float>& out, const glm::dquat& q) {
  for (double c : {q.x, q.y, q.z, q.w}) out.push_back(static_cast<float>(c));
}

struct Document {
  Json nodes = Json::array();
  Json meshes = Json::array();
  Json channels = Json::array();
  Json samplers = Json::array();
  Json scene_nodes = Json::array();
  GltfBuffer buffer;
  int times = -1;  // the accessor of the animation's input
};

void add_channel(Document& doc, int node, const char* path, int output) {
  doc.samplers.push_back({{"input", doc.times}, {"interpolation", "LINEAR"}, {"output", output}});
  doc.channels.push_back(
      {{"sampler", doc.samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

/// One figure's nodes, meshes and channels.
void add_figure(Document& doc, const GltfFigure& fig, std::size_t material) {
  assert(fig.rest != nullptr && !fig.poses.empty());
  const std::vector<BvhNode> nodes = bvh_hierarchy(*fig.rest);
  const int base = static_cast<int>(doc.nodes.size()) + 1;  // after the figure's top node
  doc.scene_nodes.push_back(doc.nodes.size());
  doc.nodes.push_back({{"name", std::string(fig.name)},
                       {"children", Json::array({base})},
                       {"extras", {{"figure", std::string(fig.name)}}}});
  // Per node its local rotations at every frame (glTF axes), the sign kept continuous.
  std::vector<std::vector<float>> rotations(nodes.size());
  std::vector<glm::dquat> previous(nodes.size(), glm::dquat(1, 0, 0, 0));
  std::vector<float> root_path;
  for (const auto& pose : fig.poses) {
    const std::vector<Mat3> w = world_rotations(nodes, *fig.rest, pose);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Mat3 parent = nodes[i].parent < 0 ? Mat3(1.0) : w[nodes[i].parent];
      previous[i] = quaternion(in_gltf_axes(glm::transpose(parent) * w[i]), previous[i]);
      push(rotations[i], previous[i]);
    }
    const Vec3 root = to_gltf(pose.joints[body::index(body::JointName::center_hip)]);
    for (int k = 0; k < 3; ++k) root_path.push_back(static_cast<float>(root[k]));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    Json node = {{"name", n.name}};
    Json children = Json::array();
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (nodes[j].parent == static_cast<int>(i)) children.push_back(base + static_cast<int>(j));
    }
    if (!children.empty()) node["children"] = children;
    // The first frame's pose, so that a reader that does not play the animation shows it.
    node["rotation"] = Json::array({rotations[i][0], rotations[i][1], rotations[i][2],
                                    rotations[i][3]});
    node["translation"] =
        i == 0 ? Json::array({root_path[0], root_path[1], root_path[2]}) : vec_json(to_gltf(n.offset));
    if (auto span = drawn_span(nodes, i)) {
      std::vector<float> positions, normals;
      bone_shape(*span, positions, normals);
      const int p = doc.buffer.add_floats(positions, 3, kGltfArrayBuffer, true);
      const int nn = doc.buffer.add_floats(normals, 3, kGltfArrayBuffer, false);
      doc.meshes.push_back(
          {{"name", std::string(fig.name) + " " + n.name},
           {"primitives",
            Json::array({{{"attributes", {{"POSITION", p}, {"NORMAL", nn}}}, {"material", material}}})}});
      node["mesh"] = doc.meshes.size() - 1;
    }
    Json extras = {{"figure", std::string(fig.name)}};
    extras[n.helper ? "segment" : "joint"] = n.name;
    node["extras"] = extras;
    doc.nodes.push_back(std::move(node));
    add_channel(doc, base + static_cast<int>(i), "rotation",
                doc.buffer.add_floats(rotations[i], 4, std::nullopt, false));
  }
  add_channel(doc, base, "translation", doc.buffer.add_floats(root_path, 3, std::nullopt, false));
}

}  // namespace

GltfContainer gltf_container_for(const std::filesystem::path& path) {
  return path.extension() == ".gltf" ? GltfContainer::text : GltfContainer::binary;
}

void write_gltf(std::ostream& out, std::span<const GltfFigure> figures,
                const messages::Rational& seconds_per_unit, GltfContainer container) {
  assert(!figures.empty());
  Document doc;
  std::vector<float> times;
  for (const auto& pose : figures.front().poses)
    times.push_back(static_cast<float>(messages::to_double(pose.time * seconds_per_unit)));
  doc.times = doc.buffer.add_floats(times, 1, std::nullopt, true);
  Json materials = Json::array();
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const auto& c = kColours[f % kColours.size()];
    materials.push_back({{"name", std::string(figures[f].name)},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {c[0], c[1], c[2], 1.0}},
                           {"metallicFactor", 0.0},
                           {"roughnessFactor", 0.8}}}});
    add_figure(doc, figures[f], f);
  }
  Json json = {{"asset", {{"version", "2.0"}, {"generator", "labansim"}}},
               {"scene", 0},
               {"scenes", Json::array({{{"name", "run"}, {"nodes", doc.scene_nodes}}})},
               {"nodes", doc.nodes},
               {"meshes", doc.meshes},
               {"materials", materials},
               {"animations",
                Json::array({{{"name", "run"},
                              {"channels", doc.channels},
                              {"samplers", doc.samplers}}})}};
  if (container == GltfContainer::binary) {
    doc.buffer.describe(json, std::nullopt);
    write_glb(out, json.dump(), doc.buffer.bytes());
  } else {
    doc.buffer.describe(json, base64_data_uri(doc.buffer.bytes()));
    out << json.dump(1) << "\n";
  }
}

Result<void> write_gltf_file(const std::filesystem::path& path,
                             std::span<const GltfFigure> figures,
                             const messages::Rational& seconds_per_unit) {
  return write_file_atomically(path, [&](std::ostream& out) {
    write_gltf(out, figures, seconds_per_unit, gltf_container_for(path));
  });
}

}  // namespace labansim::exporters
