// ContactProcessor, part 3: the contact directions the delegates align (§5.2.1 facing), and the
// blocks whose two places this figure moves, achieved by both delegates from the same state
// (§5.2.2 "associating half of the resulting weight with each contact"; docs/contacts.md).
#include <set>
#include <tuple>

#include "actors/contact_achievement.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"

namespace labansim::monitor {

using body::Vec3;
using messages::Rational;
using messages::VirtualContact;

// §5.2 "The 'direction' registers (when non-nil) define the desired alignment": our choice,
// touch blocks align (touching surfaces face each other), and so do support blocks of a body
// place off the feet (a palm bearing weight on a barre); a support's foot is placed by the
// progression processor (§6.1). Relate blocks ("mutual addressing", §2.2.4) turn each active
// place's direction toward the other place's point; near blocks do not align (docs/contacts.md).
namespace {
bool on_a_foot(const VirtualContact& v) {
  const auto* b = std::get_if<VirtualContact::BodySource>(&v.source);
  return b != nullptr &&
         (b->which == body::SegmentName::left_foot || b->which == body::SegmentName::right_foot);
}
}  // namespace

bool aligns_directions(const messages::ContactBlock& b) {
  if (!b.place_1.direction) return false;
  switch (b.kind) {
    case messages::BlockKind::near:
      return false;
    case messages::BlockKind::relate:
      return true;
    case messages::BlockKind::support:
      if (on_a_foot(b.place_1)) return false;
      break;
    case messages::BlockKind::touch:
      break;
  }
  return std::holds_alternative<VirtualContact::ObjectSource>(b.place_2.source) ||
         b.place_2.direction.has_value();
}

bool addresses(const messages::ContactBlock& b) {
  return b.kind == messages::BlockKind::relate && aligns_directions(b);
}

std::optional<double> misfacing(const messages::ContactBlock& b, const Vec3& p1, const Vec3& p2,
                                const std::optional<Vec3>& d1, const std::optional<Vec3>& d2) {
  if (!addresses(b)) {
    if (!d1 || !d2) return std::nullopt;
    return body::angle_between(*d1, -*d2);
  }
  // Addressing: each turning place's direction against the line to the other's point.
  const Vec3 line = p2 - p1;
  if (!d1 || glm::length(line) < 1e-12) return std::nullopt;
  double angle = body::angle_between(*d1, line);
  const bool second_turns = b.role != messages::ContactBlock::Role::passive &&
                            std::holds_alternative<VirtualContact::BodySource>(b.place_2.source);
  if (second_turns && d2) angle = std::max(angle, body::angle_between(*d2, -line));
  return angle;
}

std::optional<Vec3> ContactProcessor::direction_of(Monitor& m, const State& s, int place,
                                                   const Vec3& from, Room::Moment moment) const {
  if (!aligns_directions(s.c.block)) return std::nullopt;
  const VirtualContact& v = place == 1 ? s.c.block.place_1 : s.c.block.place_2;
  if (const auto* o = std::get_if<VirtualContact::ObjectSource>(&v.source)) {
    // An object's contact direction: its outward normal at the point (our reading of "the
    // local cross of axes of the ... object" for a bar's or a box's curved or many faces).
    const auto& object = room_->objects()[o->object];
    const Vec3 at = (s.held && v.location == VirtualContact::Location::fixed)
                        ? *s.held
                        : closest_point(object, from).point;
    return glm::normalize(closest_point(object, at).normal);
  }
  if (place == 2) {
    // A sliding body place faces out of the sphere it is on (docs/contacts.md).
    if (const auto hit = slid(m, s, from, moment)) return hit->normal;
  }
  const auto& b = std::get<VirtualContact::BodySource>(v.source);
  const body::Mat3 cross = b.figure == figure_
                               ? m.data_base().cross(b.which)
                               : room_->pose(b.figure, moment, round_)
                                     .crosses[static_cast<std::size_t>(body::index(b.which))];
  const Vec3 d = cross * *v.direction;
  if (glm::length(d) < 1e-12) return std::nullopt;
  return glm::normalize(d);
}

body::SegmentName ContactProcessor::segment_of_place(const messages::ContactBlock& b, int place) {
  const VirtualContact& v = place == 1 ? b.place_1 : b.place_2;
  return std::get<VirtualContact::BodySource>(v.source).which;
}

std::optional<std::uint32_t> ContactProcessor::delegate_pair(Monitor& m, const TimedDirection& sign,
                                                             body::SegmentName segment) const {
  std::optional<std::uint32_t> best;
  std::tuple<bool, int, std::uint32_t> best_key{};
  const auto& rooting = m.data_base().rooting();
  for (const auto& p : m.pairs()) {
    if (p.processor != sign.processor || p.kind != "direction") continue;
    const auto it = started_.find(p.id);
    if (it == started_.end() || it->second < sign.start) continue;  // an earlier sign's pair
    // §5.2.1 tie rule within one processor: the augmented scope joint furthest from the segment.
    const auto key = std::make_tuple(
        !(p.fixed_end == sign.fixed_end && p.augmented_scope_joint == sign.augmented_scope_joint),
        -tree_distance(rooting, p.augmented_scope_joint, segment), p.id);
    if (!best || key < best_key) {
      best = p.id;
      best_key = key;
    }
  }
  return best;
}

bool ContactProcessor::simultaneous(const State& s) const {
  return s.mine_1 && s.mine_2 && s.c.figure_1 && *s.c.figure_1 == figure_ && s.c.figure_2 &&
         *s.c.figure_2 == figure_;
}

void ContactProcessor::achieve_together(Monitor& m, State& s, const Rational& interval) {
  const auto& b = s.c.block;
  if (s.pair_1 == 0 && s.pair_2 == 0) return;
  std::set<body::JointName> delegates;
  if (s.pair_1 != 0) delegates.insert(*b.delegate_1);
  if (s.pair_2 != 0) delegates.insert(*b.delegate_2);
  // At the contact time and during maintenance the two delegates take further rounds, each
  // from the same state again, until the points meet (our choice: at most kRounds rounds).
  constexpr int kRounds = 8;
  const bool due = now_ == b.at || (b.until && now_ > b.at && now_ <= *b.until && s.c.maintain);
  const int rounds = due ? 1 + kRounds : 1;
  for (int r = 0; r < rounds; ++r) {
    Snapshot snap;
    snap.block = b.id;
    for (int k = 1; k <= 2; ++k) {
      const auto i = static_cast<std::size_t>(k - 1);
      snap.point[i] = point_of(m, s, k, Vec3(0.0), Room::Moment::settled);
      snap.direction[i] = direction_of(m, s, k, Vec3(0.0), Room::Moment::settled);
    }
    if (r > 0) {
      const double d = glm::length(snap.point[1] - snap.point[0]);
      const bool near =
          d >= b.lower_limit - 0.1 * kAchievedSlack && d <= b.upper_limit + 0.1 * kAchievedSlack;
      const auto off =
          misfacing(b, snap.point[0], snap.point[1], snap.direction[0], snap.direction[1]);
      const bool faced = !off || *off < 0.5 * actors::kFacingTolerance;
      if (near && faced) break;
    }
    snapshot_ = snap;
    for (body::JointName j : delegates) {
      const auto done = std::get<messages::ExecuteDone>(m.converse(
          j, actors::CycleStep::execute, messages::NetworkMessage(messages::AchieveContacts{interval, {b.id}, false})));
      progress(done.contacts);
      m.note_events(done.events);
    }
    snapshot_.reset();
  }
}

}  // namespace labansim::monitor
