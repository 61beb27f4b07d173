#include "monitor/contact_delegate.hpp"

#include <algorithm>
#include <tuple>

#include "monitor/scope.hpp"

namespace labansim::monitor {

using messages::Rational;

namespace {

struct Walker {
  const body::Rooting& rooting;
  body::JointName processor;
  std::vector<TimedDirection>& out;
  std::size_t ordinal = 0;

  // Returns the end time of the instructions walked.
  Rational substream(const messages::Substream& s, Rational t) {
    for (const auto& i : s.instructions) {
      if (const auto* d = std::get_if<messages::DirectionSign>(&i)) {
        TimedDirection td;
        td.processor = processor;
        td.start = t;
        td.duration = d->duration;
        td.fixed_end = d->proximal_joint;
        td.augmented_scope_joint = d->proximal_joint;
        for (const auto& inc : d->modifiers.inclusions) {
          for (body::JointName j : inc.part_list) {
            if (j != body::JointName::center_of_gravity &&
                rooting.depth(j) < rooting.depth(td.augmented_scope_joint))
              td.augmented_scope_joint = j;
          }
        }
        td.ordinal = ordinal++;
        out.push_back(td);
      }
      t += messages::duration_of(i);
    }
    return t;
  }
};

}  // namespace

std::vector<TimedDirection> direction_timeline(const messages::FigureProgram& figure,
                                               const body::Rooting& rooting) {
  std::vector<TimedDirection> out;
  for (const auto& js : figure.streams) {
    Walker w{rooting, js.joint, out};
    Rational t(0);
    for (const auto& e : js.stream.elements) {
      if (const auto* s = std::get_if<messages::Substream>(&e)) {
        t = w.substream(*s, t);
      } else {
        const auto& c = std::get<messages::Concurrency>(e);
        Rational end = t;
        for (const auto& s2 : c.substreams) end = std::max(end, w.substream(s2, t));
        t = end;
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const TimedDirection& a, const TimedDirection& b) {
    return std::tie(a.processor, a.start) < std::tie(b.processor, b.start);
  });
  return out;
}

int tree_distance(const body::Rooting& rooting, body::JointName joint, body::SegmentName segment) {
  const auto ends = body::anatomical_ends(segment);
  const auto a = tree_path(rooting, joint, ends.proximal).size();
  const auto b = tree_path(rooting, joint, ends.distal).size();
  return static_cast<int>(std::min(a, b)) - 1;
}

std::optional<TimedDirection> choose_delegate(const std::vector<TimedDirection>& timeline,
                                              const body::Rooting& rooting,
                                              body::SegmentName segment, const Rational& at) {
  std::optional<TimedDirection> best;
  auto key = [&](const TimedDirection& d) {
    // Closest joint, furthest augmented scope joint, later start, joint order, stream order.
    return std::make_tuple(tree_distance(rooting, d.processor, segment),
                           -tree_distance(rooting, d.augmented_scope_joint, segment), -d.start,
                           d.processor, d.ordinal);
  };
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const TimedDirection& d = timeline[i];
    // The processor's latest direction signs starting before the contact: all of them when
    // several start together (a concurrency); the tie rule below chooses among them.
    if (!(d.start < at)) continue;
    bool later = false;
    for (std::size_t k = i + 1; k < timeline.size() && timeline[k].processor == d.processor; ++k)
      later = later || (d.start < timeline[k].start && timeline[k].start < at);
    if (later) continue;
    if (d.start + d.duration < at) continue;  // its duration must contain the contact time
    if (d.augmented_scope_joint == d.processor) continue;
    const Scope s = scope_tree(rooting, d.augmented_scope_joint, d.processor);
    if (!s.segments.test(static_cast<std::size_t>(body::index(segment)))) continue;
    if (!best || key(d) < key(*best)) best = d;
  }
  return best;
}

body::JointName distal_joint(const body::Rooting& rooting, body::SegmentName segment) {
  return rooting.distal_of(segment);
}

body::JointName default_fixed_end(const body::Rooting& rooting, body::JointName joint) {
  body::JointName j = joint;
  for (int k = 0; k < 3; ++k) {
    const auto up = rooting.parent(j);
    if (!up) break;
    j = *up;
  }
  return j;
}

}  // namespace labansim::monitor
