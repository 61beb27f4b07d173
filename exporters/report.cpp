#include "exporters/report.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

constexpr std::size_t kNameColumn = 24;
constexpr std::size_t kNumberColumn = 10;
/// Newtons in the supports' weights.
constexpr int kWeightDecimals = 3;

void pad_right(std::string& s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
}

std::string pad_left(std::string s, std::size_t width) {
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

std::string joined(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += ", ";
    s += names[i];
  }
  return s;
}

std::string with_source(std::string s, const std::string& source) {
  if (!source.empty()) s += "  [" + source + "]";
  return s;
}

std::string feature_of(body::SegmentName s, const std::string& feature) {
  std::string out(body::name(s));
  if (!feature.empty()) out += " (" + feature + ")";
  return out;
}

struct Describe {
  std::string operator()(const InstructionStarted& e) const {
    return with_source(
        e.processor + ": " + e.instruction + " for " + messages::to_string(e.duration), e.source);
  }
  std::string operator()(const InstructionFinished& e) const {
    return with_source(e.processor + ": " + e.instruction + (e.completed ? "" : " (stopped short)"),
                       e.source);
  }
  std::string operator()(const LimitEvent& e) const {
    std::string s = e.processor + ": " + std::string(name(e.reason)) + " at " +
                    std::string(body::name(e.joint));
    if (e.segment != body::SegmentName::room) {
      s += " (" + std::string(body::name(e.segment)) + ")";
    }
    s += ", " + number_text(e.residual, 6) + " not done";
    if (!e.instruction.empty()) s += ", in " + e.instruction;
    return s;
  }
  std::string operator()(const CollisionEvent& e) const {
    const body::Collision& c = e.collision;
    return feature_of(c.a, c.feature_a) + " with " + feature_of(c.b, c.feature_b) + ", " +
           number_text(c.depth * 1000.0, 3) + " mm deep";
  }
  std::string operator()(const ContactEvent& e) const {
    if (e.status == "facing short") {
      // §5.2.1: the facing the limits cut short, with what was left and where.
      std::string s = e.status + ": " + e.point + " with " + e.with + ", " +
                      number_text(e.angle / body::kDegree, 3) + " deg left";
      if (e.limit) {
        s += ", " + std::string(name(reason_of(e.limit->kind))) + " at " +
             std::string(body::name(e.limit->joint)) + " (" +
             std::string(body::name(e.limit->segment)) + ")";
      } else {
        s += ", no limit reported";
      }
      return s;
    }
    if (!e.status.empty()) {
      return e.status + ": " + e.point + " with " + e.with + ", distance " +
             number_text(e.distance * 1000.0, 3) + " mm";
    }
    return e.point + (e.made ? " touches " : " leaves ") + e.with;
  }
  std::string operator()(const NoteEvent& e) const { return e.text; }
};

void write_positions(std::string& out, const Frame::Figure& f, int decimals) {
  out += "  ";
  out += f.name;
  out += '\n';
  std::string header = "    joint";
  pad_right(header, kNameColumn + 4);
  header +=
      pad_left("x", kNumberColumn) + pad_left("y", kNumberColumn) + pad_left("z", kNumberColumn);
  out += header;
  out += '\n';
  for (int i = 0; i < body::kJointCount; ++i) {
    std::string row = "    " + std::string(body::name(body::joint_at(i)));
    pad_right(row, kNameColumn + 4);
    const body::Vec3& p = f.pose->joints[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) {
      std::string n;
      append_number(n, p[k], decimals);
      // Fixed columns: pad the dropped zeros back so the points line up.
      const auto point = n.find('.');
      const std::size_t have = point == std::string::npos ? 0 : n.size() - point - 1;
      if (point == std::string::npos && decimals > 0) n += '.';
      n.append(static_cast<std::size_t>(decimals) - have, '0');
      row += pad_left(n, kNumberColumn);
    }
    out += row;
    out += '\n';
  }
  out += "    supports: " + joined(f.pose->supports) + '\n';
  // §5.2 the weight register of the support contacts bearing weight (docs/outputs.md).
  if (!f.pose->weights.empty()) {
    std::vector<std::string> borne;
    for (const auto& [pair, newtons] : f.pose->weights) {
      std::string w = pair + " ";
      append_number(w, newtons, kWeightDecimals);  // 1 mN
      borne.push_back(w + " N");
    }
    out += "    weights: " + joined(borne) + '\n';
  }
  out += "    contacts: " + joined(f.pose->contacts) + '\n';
}

}  // namespace

std::string event_line(const ReportEvent& e) {
  std::string s = messages::to_string(e.time);
  pad_right(s, 10);
  s += "  ";
  s += e.figure.empty() ? "-" : e.figure;
  s += "  ";
  std::string kind(kind_name(e));
  pad_right(kind, 9);
  s += kind;
  s += "  ";
  s += std::visit(Describe{}, e.what);
  return s;
}

namespace {

constexpr std::array<std::string_view, 6> kKinds = {"started",   "finished", "limit",
                                                    "collision", "contact",  "note"};

}  // namespace

bool before(const OrderedEvent& a, const OrderedEvent& b) {
  const int t = messages::compare(a.event.time, b.event.time);
  if (t != 0) return t < 0;
  if (a.order.figure != b.order.figure) return a.order.figure < b.order.figure;
  if (a.order.source != b.order.source) return a.order.source < b.order.source;
  return a.order.sequence < b.order.sequence;
}

void ReportWriter::add_events(std::vector<OrderedEvent> events) {
  for (OrderedEvent& e : events) {
    if (closed_ && messages::compare(e.event.time, *closed_) <= 0) ++late_;
    pending_.push_back(std::move(e));
  }
}

void ReportWriter::write_events(std::ostream& body, const messages::Rational* until) {
  auto due = [&](const OrderedEvent& e) {
    return until == nullptr || messages::compare(e.event.time, *until) <= 0;
  };
  const auto split = std::stable_partition(pending_.begin(), pending_.end(), due);
  std::sort(pending_.begin(), split, before);
  if (pending_.begin() != split) body << "  events:\n";
  for (auto it = pending_.begin(); it != split; ++it) {
    body << "    " << event_line(it->event) << '\n';
    ++events_;
    for (std::size_t k = 0; k < kKinds.size(); ++k) {
      if (kind_name(it->event) == kKinds[k]) ++counts_[k];
    }
  }
  pending_.erase(pending_.begin(), split);
  if (until != nullptr) closed_ = *until;
}

void ReportWriter::add_frame(const Frame& frame, std::ostream& body) {
  if (last_frame_) write_events(body, &*last_frame_);
  body << "\nframe at " << number_text(frame.seconds, 6) << " s (time "
       << messages::to_string(frame.time) << ")\n";
  tables_.clear();
  if (options_.positions) {
    for (const Frame::Figure& ff : frame.figures) write_positions(tables_, ff, options_.decimals);
  }
  body << tables_;
  last_frame_ = frame.time;
  ++frames_;
}

void ReportWriter::close(std::ostream& body) {
  if (last_frame_) write_events(body, &*last_frame_);
  if (!pending_.empty()) {
    body << "\nafter the last frame\n";
    write_events(body, nullptr);
  }
  // Summary: how many of each kind, in the kinds' fixed order.
  body << "\nsummary:";
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    body << (k == 0 ? " " : ", ") << kKinds[k] << ' ' << counts_[k];
  }
  body << '\n';
}

void ReportWriter::write_head(std::ostream& out) const {
  out << "labansim report" << (options_.title.empty() ? "" : ": " + options_.title) << '\n';
  out << frames_ << " frames, " << events_ << " events\n";
}

void write_report(std::ostream& out, std::span<const Frame> frames,
                  std::span<const ReportEvent> events, const ReportOptions& options) {
  ReportWriter writer(options);
  std::vector<OrderedEvent> ordered;
  for (std::size_t i = 0; i < events.size(); ++i) ordered.push_back({events[i], {0, 0, i}});
  writer.add_events(std::move(ordered));
  std::ostringstream body;
  for (const Frame& f : frames) writer.add_frame(f, body);
  writer.close(body);
  writer.write_head(out);
  out << body.str();
}

}  // namespace labansim::exporters
