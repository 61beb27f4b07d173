#include "exporters/report.hpp"

#include <algorithm>
#include <array>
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

void write_positions(std::ostream& out, const Frame::Figure& f, int decimals) {
  out << "  " << f.name << '\n';
  std::string header = "    joint";
  pad_right(header, kNameColumn + 4);
  header +=
      pad_left("x", kNumberColumn) + pad_left("y", kNumberColumn) + pad_left("z", kNumberColumn);
  out << header << '\n';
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
    out << row << '\n';
  }
  out << "    supports: " << joined(f.pose->supports) << '\n';
  // §5.2 the weight register of the support contacts bearing weight (docs/outputs.md).
  if (!f.pose->weights.empty()) {
    std::vector<std::string> borne;
    for (const auto& [pair, newtons] : f.pose->weights) {
      std::string w = pair + " ";
      append_number(w, newtons, kWeightDecimals);  // 1 mN
      borne.push_back(w + " N");
    }
    out << "    weights: " << joined(borne) << '\n';
  }
  out << "    contacts: " << joined(f.pose->contacts) << '\n';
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

void write_report(std::ostream& out, std::span<const Frame> frames,
                  std::span<const ReportEvent> events, const ReportOptions& options) {
  std::vector<const ReportEvent*> sorted;
  sorted.reserve(events.size());
  for (const ReportEvent& e : events) sorted.push_back(&e);
  std::stable_sort(sorted.begin(), sorted.end(), [](const ReportEvent* a, const ReportEvent* b) {
    return messages::compare(a->time, b->time) < 0;
  });

  out << "labansim report" << (options.title.empty() ? "" : ": " + options.title) << '\n';
  out << frames.size() << " frames, " << events.size() << " events\n";
  std::size_t next = 0;
  auto write_events_until = [&](const messages::Rational* until) {
    bool any = false;
    while (next < sorted.size() &&
           (until == nullptr || messages::compare(sorted[next]->time, *until) <= 0)) {
      if (!any) out << "  events:\n";
      any = true;
      out << "    " << event_line(*sorted[next]) << '\n';
      ++next;
    }
  };
  for (const Frame& f : frames) {
    out << "\nframe at " << number_text(f.seconds, 6) << " s (time " << messages::to_string(f.time)
        << ")\n";
    if (options.positions) {
      for (const Frame::Figure& ff : f.figures) write_positions(out, ff, options.decimals);
    }
    write_events_until(&f.time);
  }
  if (next < sorted.size()) {
    out << "\nafter the last frame\n";
    write_events_until(nullptr);
  }

  // Summary: how many of each kind, in the kinds' fixed order.
  constexpr std::array<std::string_view, 6> kKinds = {"started",   "finished", "limit",
                                                      "collision", "contact",  "note"};
  std::array<std::size_t, kKinds.size()> counts{};
  for (const ReportEvent& e : events) {
    for (std::size_t k = 0; k < kKinds.size(); ++k) {
      if (kind_name(e) == kKinds[k]) ++counts[k];
    }
  }
  out << "\nsummary:";
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    out << (k == 0 ? " " : ", ") << kKinds[k] << ' ' << counts[k];
  }
  out << '\n';
}

}  // namespace labansim::exporters
