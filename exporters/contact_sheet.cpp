#include "exporters/contact_sheet.hpp"

#include <array>

#include <algorithm>
#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

using body::Vec3;

constexpr std::array<const char*, 4> kColours{"#c8501a", "#1a62c8", "#2f8f3f", "#8f3a8f"};
constexpr double kLabel = 0.35;   // metres under the floor for the time labels
constexpr double kHeader = 0.45;  // metres above the first row for the title and row names

/// A view: which room axis runs to the picture's right.
struct View {
  const char* name;
  int axis;     // 0: X, 1: Y
  double sign;  // +1: the axis runs right
};
constexpr std::array<View, 2> kViews{{{"front", 1, 1.0}, {"side (from the right)", 0, 1.0}}};

std::string n(double v) { return number_text(v, 2); }

/// XML text (&, <, > and quotes escaped).
std::string xml(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Cell {
  double left, floor;  // pixels: the cell's left edge and its floor line
  double centre;       // metres along the view's axis at the cell's centre
};

class Sheet {
 public:
  Sheet(std::ostream& out, const ContactSheetOptions& o) : out_(out), o_(o) {}

  double x(const Cell& c, const View& v, const Vec3& p) const {
    return c.left + (o_.cell_width / 2 + v.sign * (p[v.axis] - c.centre)) * o_.scale;
  }
  double y(const Cell& c, const Vec3& p) const { return c.floor - p.z * o_.scale; }

  void line(double x1, double y1, double x2, double y2, const char* colour, double width) {
    out_ << "<line x1=\"" << n(x1) << "\" y1=\"" << n(y1) << "\" x2=\"" << n(x2) << "\" y2=\""
         << n(y2) << "\" stroke=\"" << colour << "\" stroke-width=\"" << n(width) << "\"/>\n";
  }
  void circle(double cx, double cy, double r, const char* fill) {
    out_ << "<circle cx=\"" << n(cx) << "\" cy=\"" << n(cy) << "\" r=\"" << n(r) << "\" fill=\""
         << fill << "\"/>\n";
  }
  void text(double tx, double ty, const std::string& s, int size, const char* anchor = "middle") {
    out_ << "<text x=\"" << n(tx) << "\" y=\"" << n(ty) << "\" font-size=\"" << size
         << "\" text-anchor=\"" << anchor << "\">" << xml(s) << "</text>\n";
  }

  /// One figure's pose in one cell and view.
  void figure(const Cell& c, const View& v, const messages::PoseRecord& p, const char* colour) {
    auto at = [&](body::JointName j) { return p.joints[static_cast<std::size_t>(body::index(j))]; };
    for (int s = 0; s < body::kBodySegmentCount; ++s) {
      const auto seg = body::segment_at(s);
      const auto ends = body::anatomical_ends(seg);
      const bool foot = seg == body::SegmentName::left_foot || seg == body::SegmentName::right_foot;
      const Vec3 a = at(ends.proximal), b = at(ends.distal);
      line(x(c, v, a), y(c, a), x(c, v, b), y(c, b), foot ? "#222" : colour, foot ? 4 : 2.5);
    }
    for (int j = 0; j < body::kBodyJointCount; ++j) {
      const Vec3 q = p.joints[static_cast<std::size_t>(j)];
      circle(x(c, v, q), y(c, q), 2.2, "#333");
    }
    // Supports: a green triangle on the floor line under each supporting joint.
    for (const auto& support : p.supports) {
      const auto joint = body::joint_from_name(support.substr(0, support.find(':')));
      if (!joint) continue;
      const double sx = x(c, v, at(*joint));
      out_ << "<path d=\"M" << n(sx) << " " << n(c.floor + 1) << " l-5 9 h10 z\" fill=\"#2a8f4a\"/>\n";
    }
    const Vec3 g = at(body::JointName::center_of_gravity);
    line(x(c, v, g), y(c, g), x(c, v, g), c.floor, "#d8a800", 1);
    circle(x(c, v, g), y(c, g), 4, "#d8a800");
  }

 private:
  std::ostream& out_;
  const ContactSheetOptions& o_;
};

/// The mean centre of gravity of a frame's figures along `axis`.
double centre_of(const Frame& f, int axis) {
  double sum = 0;
  for (const auto& fig : f.figures)
    sum += fig.pose->joints[static_cast<std::size_t>(body::index(body::JointName::center_of_gravity))][axis];
  return f.figures.empty() ? 0 : sum / static_cast<double>(f.figures.size());
}

}  // namespace

std::vector<std::size_t> sheet_frames(std::size_t frame_count, std::size_t count) {
  std::vector<std::size_t> out;
  if (frame_count == 0) return out;
  if (count >= frame_count) count = frame_count;
  if (count <= 1) return {0};
  for (std::size_t k = 0; k < count; ++k) out.push_back(k * (frame_count - 1) / (count - 1));
  return out;
}

void write_contact_sheet(std::ostream& out, std::span<const Frame> frames,
                         const ContactSheetOptions& o) {
  const double cell_w = o.cell_width * o.scale;
  const double row_h = (o.cell_height + kLabel) * o.scale;
  const double width = cell_w * static_cast<double>(std::max<std::size_t>(1, frames.size()));
  const double height = kHeader * o.scale + row_h * kViews.size();
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << n(width) << "\" height=\""
      << n(height) << "\" viewBox=\"0 0 " << n(width) << " " << n(height)
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fbfaf6\"/>\n";
  Sheet sheet(out, o);
  sheet.text(8, 20, o.title, 16, "start");
  std::string names;
  if (!frames.empty())
    for (std::size_t f = 0; f < frames.front().figures.size(); ++f)
      names += (f ? ", " : " — ") + std::string(frames.front().figures[f].name) + " (" +
               kColours[f % kColours.size()] + ")";
  sheet.text(8, 38, "front and side views; feet black, supports green, centre of gravity yellow" +
                        names, 11, "start");
  for (std::size_t r = 0; r < kViews.size(); ++r) {
    const View& v = kViews[r];
    const double top = kHeader * o.scale + row_h * static_cast<double>(r);
    const double floor = top + o.cell_height * o.scale;
    sheet.text(4, top + 12, v.name, 11, "start");
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Cell c{cell_w * static_cast<double>(k), floor, centre_of(frames[k], v.axis)};
      sheet.line(c.left + 4, floor, c.left + cell_w - 4, floor, "#999", 1);
      const double origin = sheet.x(c, v, Vec3(0.0));
      if (origin > c.left && origin < c.left + cell_w) sheet.line(origin, floor, origin, floor + 5, "#999", 1);
      for (std::size_t f = 0; f < frames[k].figures.size(); ++f)
        sheet.figure(c, v, *frames[k].figures[f].pose, kColours[f % kColours.size()]);
      sheet.text(c.left + cell_w / 2, floor + 26,
                 "t = " + number_text(frames[k].seconds, 3) + " s (" +
                     messages::to_string(frames[k].time) + ")", 12);
    }
  }
  out << "</svg>\n";
}

}  // namespace labansim::exporters
