#include "exporters/frames.hpp"

#include "exporters/atomic_file.hpp"
#include "exporters/json_text.hpp"
#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

void append_names(std::string& out, const std::vector<std::string>& names) {
  out += '[';
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ',';
    append_json_string(out, names[i]);
  }
  out += ']';
}

// The figure's members, without braces: joints, supports, contacts[, weights].
void append_figure_members(std::string& out, const messages::PoseRecord& f) {
  out += "\"joints\":{";
  for (int i = 0; i < body::kJointCount; ++i) {
    if (i > 0) out += ',';
    append_json_string(out, body::name(body::joint_at(i)));
    out += ":[";
    const body::Vec3& p = f.joints[static_cast<std::size_t>(i)];
    append_number(out, p.x, kFrameDecimals);
    out += ',';
    append_number(out, p.y, kFrameDecimals);
    out += ',';
    append_number(out, p.z, kFrameDecimals);
    out += ']';
  }
  out += "},\"supports\":";
  append_names(out, f.supports);
  out += ",\"contacts\":";
  append_names(out, f.contacts);
  // §5.2 the weight register, only when a support contact bears weight (docs/outputs.md).
  if (!f.weights.empty()) {
    out += ",\"weights\":{";
    for (std::size_t i = 0; i < f.weights.size(); ++i) {
      if (i > 0) out += ',';
      append_json_string(out, f.weights[i].first);
      out += ':';
      append_number(out, f.weights[i].second, kWeightDecimals);
    }
    out += '}';
  }
}

}  // namespace

std::string frame_line(const Frame& frame) {
  std::string out;
  out.reserve(256 + 1200 * frame.figures.size());
  out += "{\"t\":";
  append_number(out, frame.seconds, kFrameDecimals);
  out += ",\"time\":";
  append_json_string(out, messages::to_string(frame.time));
  // One figure: the shape, the figure's members at the top; several: nested by name.
  if (frame.figures.size() == 1) {
    out += ",\"figure\":";
    append_json_string(out, frame.figures[0].name);
    out += ',';
    append_figure_members(out, *frame.figures[0].pose);
    out += "}\n";
    return out;
  }
  out += ",\"figures\":{";
  for (std::size_t i = 0; i < frame.figures.size(); ++i) {
    if (i > 0) out += ',';
    append_json_string(out, frame.figures[i].name);
    out += ":{";
    append_figure_members(out, *frame.figures[i].pose);
    out += '}';
  }
  out += "}}\n";
  return out;
}

void write_frame(std::ostream& out, const Frame& frame) { out << frame_line(frame); }

void write_frames(std::ostream& out, std::span<const Frame> frames) {
  for (const Frame& f : frames) write_frame(out, f);
}

Result<void> write_frames_file(const std::filesystem::path& path, std::span<const Frame> frames) {
  return write_file_atomically(path, [&](std::ostream& out) { write_frames(out, frames); });
}

}  // namespace labansim::exporters
