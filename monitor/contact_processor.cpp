#include "monitor/contact_processor.hpp"

#include <algorithm>
#include <set>

#include "actors/contact_achievement.hpp"
#include "monitor/monitor.hpp"

namespace labansim::monitor {

using body::Vec3;
using messages::Rational;
using messages::VirtualContact;
using Status = ContactRecord::Status;

std::string_view name(Status s) {
  static constexpr std::string_view names[] = {"made",   "failed",   "maintained",
                                               "broken", "released", "facing short"};
  return names[static_cast<int>(s)];
}

ContactProcessor::ContactProcessor(std::size_t figure, const std::vector<CompiledBlock>& blocks,
                                   std::shared_ptr<Room> room, Rational lead, Rational horizon)
    : figure_(figure), room_(std::move(room)), lead_(lead), horizon_(horizon) {
  for (const auto& b : blocks) {
    if (b.figure_1 != figure && b.figure_2 != figure) continue;
    State s;
    s.c = b;
    s.owner = b.figure_1 == figure;
    s.mine_1 = s.owner;
    s.mine_2 = b.block.role == messages::ContactBlock::Role::active && b.figure_2 == figure;
    states_.push_back(std::move(s));
  }
}

Vec3 ContactProcessor::point_of(Monitor& m, const State& s, int place, const Vec3& from,
                                Room::Moment moment) const {
  const VirtualContact& v = place == 1 ? s.c.block.place_1 : s.c.block.place_2;
  if (const auto* o = std::get_if<VirtualContact::ObjectSource>(&v.source)) {
    // A fixed location keeps the point where the contact was made; sliding follows (§5.2).
    if (s.held && v.location == VirtualContact::Location::fixed) return *s.held;
    return closest_point(room_->objects()[o->object], from).point;
  }
  const auto& b = std::get<VirtualContact::BodySource>(v.source);
  if (place == 2) {
    // §5.2 a sliding body place: the nearest point of its segment's surface (docs/contacts.md).
    if (const auto hit = slid(m, s, from, moment)) return hit->point;
  }
  const auto [origin, cross] = frame_of(m, b, moment);
  if (place == 1 && active_slides(s) && now_ > s.c.block.at) {
    return body::slide_on_spheres(m.data_base().segment(b.which).surface, origin, cross,
                                  origin + cross * v.point,
                                  [&](const Vec3& p) { return point_of(m, s, 2, p, moment); });
  }
  if (free_on_sphere(s, place)) {
    // The sphere's point nearest the object (§5.2; for the floor, its lowest point).
    const auto& sphere = m.data_base().segment(b.which).surface[*b.using_sphere];
    const VirtualContact& w = place == 1 ? s.c.block.place_2 : s.c.block.place_1;
    const auto& object = room_->objects()[std::get<VirtualContact::ObjectSource>(w.source).object];
    const Vec3 centre = origin + cross * sphere.origin;
    const Vec3 toward = s.held && w.location == VirtualContact::Location::fixed
                            ? *s.held
                            : closest_point(object, centre).point;
    return body::sphere_point_toward(sphere, origin, cross, toward);
  }
  if (s.part && b.using_sphere && b.figure == figure_) {
    // A support part: the lowest point of its sphere (docs/contacts.md).
    const auto& sphere = m.data_base().segment(b.which).surface[*b.using_sphere];
    return origin + cross * sphere.origin - Vec3(0, 0, sphere.radius);
  }
  return origin + cross * v.point;
}

std::pair<Vec3, body::Mat3> ContactProcessor::frame_of(Monitor& m,
                                                       const messages::ContactBodySource& b,
                                                       Room::Moment moment) const {
  const auto proximal = body::anatomical_ends(b.which).proximal;
  if (b.figure == figure_) return {m.data_base().position(proximal), m.data_base().cross(b.which)};
  const auto& pose = room_->pose(b.figure, moment, round_);
  return {pose.joints[static_cast<std::size_t>(body::index(proximal))],
          pose.crosses[static_cast<std::size_t>(body::index(b.which))]};
}

bool ContactProcessor::slides(const State& s) {
  const VirtualContact& v = s.c.block.place_2;
  return v.location == VirtualContact::Location::sliding &&
         std::holds_alternative<VirtualContact::BodySource>(v.source) &&
         s.c.block.role == messages::ContactBlock::Role::passive && !s.part;
}

std::optional<SurfaceHit> ContactProcessor::slid(Monitor& m, const State& s, const Vec3& from,
                                                 Room::Moment moment) const {
  // §5.2 "location = sliding": after the contact is made the point is free on the segment's
  // surface; before, the approach aims at the sign's surface point (our choice).
  if (!s.sliding || !slides(s)) return std::nullopt;
  const auto& b = std::get<VirtualContact::BodySource>(s.c.block.place_2.source);
  const auto [origin, cross] = frame_of(m, b, moment);
  return closest_point_on_spheres(s.c.surface_2, origin, cross, from);
}

bool ContactProcessor::active_slides(const State& s) {
  const VirtualContact& v = s.c.block.place_1;
  const auto* b = std::get_if<VirtualContact::BodySource>(&v.source);
  return b != nullptr && v.location == VirtualContact::Location::sliding && !s.part &&
         aligns_directions(s.c.block) && v.direction &&
         std::holds_alternative<VirtualContact::ObjectSource>(s.c.block.place_2.source);
}

bool ContactProcessor::free_on_sphere(const State& s, int place) {
  const VirtualContact& v = place == 1 ? s.c.block.place_1 : s.c.block.place_2;
  const VirtualContact& w = place == 1 ? s.c.block.place_2 : s.c.block.place_1;
  const auto* b = std::get_if<VirtualContact::BodySource>(&v.source);
  return b != nullptr && b->using_sphere && v.location == VirtualContact::Location::sliding &&
         !s.part && !aligns_directions(s.c.block) &&
         std::holds_alternative<VirtualContact::ObjectSource>(w.source);
}

std::pair<Vec3, Vec3> ContactProcessor::points_now(Monitor& m, const State& s,
                                                   Room::Moment moment) const {
  const Vec3 p1 = point_of(m, s, 1, Vec3(0.0), moment);
  return {p1, point_of(m, s, 2, p1, moment)};
}

double ContactProcessor::distance_now(Monitor& m, const State& s, Room::Moment moment) const {
  const auto [p1, p2] = points_now(m, s, moment);
  return glm::length(p2 - p1);
}

void ContactProcessor::attach(Monitor& m, State& s, int place, const Rational& time) {
  auto& b = s.c.block;
  const auto& sign = place == 1 ? s.c.sign_1 : s.c.sign_2;
  const body::JointName delegate = place == 1 ? *b.delegate_1 : *b.delegate_2;
  messages::AttachContact a;
  a.block = b.id;
  a.sign = b.sign;
  a.place = static_cast<std::uint8_t>(place);
  a.contact = place == 1 ? b.place_1 : b.place_2;
  // The delegate's copy: the direction only when the block aligns, and sliding only when the
  // place is free or slides as an active place (docs/contacts.md, "Sliding and fixed places").
  if (!aligns_directions(b)) a.contact.direction.reset();
  if (!free_on_sphere(s, place) && !(place == 1 && active_slides(s)))
    a.contact.location = VirtualContact::Location::fixed;
  a.at = b.at;
  a.until = b.until;
  a.lower_limit = b.lower_limit;
  a.upper_limit = b.upper_limit;
  a.addressing = b.kind == messages::BlockKind::relate;
  a.other_slides =
      (place == 1 ? b.place_2 : b.place_1).location == VirtualContact::Location::sliding;
  const auto other = place == 1 ? s.c.figure_2 : s.c.figure_1;
  a.other_figure = (other && *other != figure_) || simultaneous(s);
  const auto& rooting = m.data_base().rooting();
  a.fixed_end = sign ? sign->fixed_end : default_fixed_end(rooting, delegate);
  if (time < b.at) {
    bool found = false;
    if (sign && time >= sign->start) {
      if (const auto pair = delegate_pair(m, *sign, segment_of_place(b, place))) {
        a.pair = *pair;
        a.duration_interval = b.at - sign->start;
        found = true;
      }
    }
    if (!found) {
      if (time < b.at - lead_) return;
      // §5.2.1: no delegate instruction: one is generated for the interval before the contact.
      a.pair = 0;
      a.generated = b.at - time;
      a.duration_interval = a.generated;
    }
  } else {
    // §5.2.3: the instruction ended before `until`: a (0, 0, 0) movement holds the contact.
    a.pair = 0;
    a.generated = *b.until - time;
  }
  a.initial_distance = distance_now(m, s, Room::Moment::settled);
  if (b.initial_distance == 0.0) b.initial_distance = a.initial_distance;
  (place == 1 ? b.duration_interval_1 : b.duration_interval_2) = a.duration_interval;
  const auto ack =
      std::get<messages::ContactAck>(m.converse(delegate, actors::CycleStep::contacts, messages::NetworkMessage(a)));
  if (!ack.pair) return;
  (place == 1 ? s.pair_1 : s.pair_2) = ack.pair->id;
  if (a.pair == 0) m.add_pair(*ack.pair);
}

void ContactProcessor::step(Monitor& m, const Rational& time) {
  now_ = time;
  for (const auto& p : m.pairs()) started_.emplace(p.id, time);
  // A pair no longer listed has ended: its start is not asked again (ids are not reused).
  std::erase_if(started_, [&](const auto& kv) {
    return std::none_of(m.pairs().begin(), m.pairs().end(),
                        [&](const auto& p) { return p.id == kv.first; });
  });
  for (State& s : states_) {
    s.moved_1 = s.moved_2 = false;
    s.facing_left = {};
    s.facing_limit = {};
    if (s.finished) continue;
    const auto& b = s.c.block;
    if (s.part && !std::get<VirtualContact::BodySource>(s.c.block.place_1.source).using_sphere) {
      // The part's sphere: nearest the ankle (heel), the middle (sole) or the end (toe).
      auto& src = std::get<VirtualContact::BodySource>(s.c.block.place_1.source);
      const auto& seg = m.data_base().segment(src.which);
      const double goal = *s.part == messages::SupportPart::heel   ? 0.0
                          : *s.part == messages::SupportPart::sole ? 0.5 * seg.distance
                                                                   : seg.distance;
      std::size_t best = 0;
      for (std::size_t i = 1; i < seg.surface.size(); ++i) {
        if (std::abs(seg.surface[i].origin.z - goal) < std::abs(seg.surface[best].origin.z - goal))
          best = i;
      }
      if (!seg.surface.empty()) src.using_sphere = best;
    }
    if (!s.passive_joint && b.role == messages::ContactBlock::Role::passive && s.c.figure_2 &&
        *s.c.figure_2 == figure_) {
      // The segment end nearer the passive point (the cross's Z runs proximal to distal).
      const auto which = std::get<VirtualContact::BodySource>(b.place_2.source).which;
      const auto ends = body::anatomical_ends(which);
      s.passive_joint = b.place_2.point.z > 0.5 * m.data_base().segment(which).distance
                            ? ends.distal
                            : ends.proximal;
    }
    for (int place = 1; place <= 2; ++place) {
      if (!(place == 1 ? s.mine_1 : s.mine_2) || s.generated_support) continue;
      std::uint32_t& pair = place == 1 ? s.pair_1 : s.pair_2;
      const bool maintaining = time >= b.at && s.c.maintain && b.until && time < *b.until;
      if (pair != 0 && maintaining) {
        const bool alive = std::any_of(m.pairs().begin(), m.pairs().end(),
                                       [&](const auto& p) { return p.id == pair; });
        if (!alive) pair = 0;
      }
      if (pair == 0 && (time < b.at || maintaining)) attach(m, s, place, time);
    }
    if (time == b.at) judge(m, s, time);
  }
}

std::optional<Rational> ContactProcessor::next_time(const Rational& time) const {
  std::optional<Rational> best;
  auto consider = [&](const Rational& t) {
    if (t > time && t <= horizon_ && (!best || t < *best)) best = t;
  };
  for (const State& s : states_) {
    if (s.finished) continue;
    const auto& b = s.c.block;
    consider(b.at);
    if (b.at > lead_) consider(b.at - lead_);
    if (b.until) consider(*b.until);
  }
  return best;
}

messages::NetworkMessage ContactProcessor::answer(Monitor& m, const messages::ContactQuery& q) {
  for (const State& s : states_) {
    if (s.c.block.id != q.block) continue;
    const int other = q.place == 1 ? 2 : 1;
    messages::ContactPoint r;
    if (snapshot_ && snapshot_->block == q.block) {
      // Both delegates move from the same state: neither moves last (§5.2.2, half each).
      const auto k = static_cast<std::size_t>(other - 1);
      r = messages::ContactPoint{snapshot_->point[k], false, snapshot_->direction[k]};
    } else {
      r.point = point_of(m, s, other, q.from, Room::Moment::executed);
      r.direction = direction_of(m, s, other, q.from, Room::Moment::executed);
    }
    if (addresses(s.c.block)) {
      // Addressing: the direction the asker is to face is toward the other place's point;
      // sent as the direction from that point to the asker (its goal is the opposite).
      const Vec3 back = q.from - r.point;
      r.direction =
          glm::length(back) < 1e-12 ? std::nullopt : std::optional<Vec3>(glm::normalize(back));
      r.addressing = true;
    }
    if (snapshot_ && snapshot_->block == q.block) return r;
    const bool passive = other == 2 && s.c.block.role == messages::ContactBlock::Role::passive;
    const bool other_here = other == 1 ? s.mine_1 : s.mine_2;
    r.last = passive || (other_here && (other == 1 ? s.moved_1 : s.moved_2));
    return r;
  }
  return messages::ContactPoint{q.from, true};
}

void ContactProcessor::progress(const std::vector<messages::ContactProgress>& reports) {
  for (const auto& p : reports) {
    for (State& s : states_) {
      if (s.c.block.id != p.block) continue;
      auto& b = s.c.block;
      b.difference_vector = p.difference_vector;
      b.current_distance = p.current_distance;
      (p.place == 1 ? b.influence_1 : b.influence_2) = p.influence;
      (p.place == 1 ? s.moved_1 : s.moved_2) = true;
      const auto k = static_cast<std::size_t>(p.place == 1 ? 0 : 1);
      if (p.facing_left) {
        s.facing_left[k] = p.facing_left;
        // The limit met in any round of the cycle (a later round at the limit may meet none).
        if (p.facing_limit) s.facing_limit[k] = p.facing_limit;
      }
    }
  }
}

void ContactProcessor::after_execute(Monitor& m, const Rational& time, const Rational& interval) {
  if (room_->figures_touch() && room_->figures() > 1) {
    auto pose = [&] {
      Room::Pose p;
      for (int i = 0; i < body::kJointCount; ++i)
        p.joints[static_cast<std::size_t>(i)] = m.data_base().position(body::joint_at(i));
      for (int i = 0; i < body::kBodySegmentCount; ++i)
        p.crosses[static_cast<std::size_t>(i)] = m.data_base().cross(body::segment_at(i));
      return p;
    };
    round_ = 0;
    room_->publish_and_wait(figure_, pose(), Room::Moment::executed, round_);
    // Contacts with other figures: every figure's delegates move at once, against the others'
    // positions after step 4 (docs/contacts.md, "Two figures"); when one is due, further
    // rounds, both places moving at once in each, the same number for every figure (the
    // barrier counts them).
    constexpr int kRounds = 8;
    const int rounds = room_->due(time + interval) ? 1 + kRounds : 1;
    for (int r = 0; r < rounds; ++r) {
      std::set<body::JointName> delegates;
      std::vector<std::uint32_t> turn;
      for (const State& s : states_) {
        const bool cross = s.c.figure_1 && s.c.figure_2 && *s.c.figure_1 != *s.c.figure_2;
        if (!cross || s.finished) continue;
        // Every round both places at once, against the poses of the round before (½ each:
        // docs/contacts.md, "Two figures").
        const bool one = s.mine_1 && s.pair_1 != 0;
        const bool two = s.mine_2 && s.pair_2 != 0;
        if (one) delegates.insert(*s.c.block.delegate_1);
        if (two) delegates.insert(*s.c.block.delegate_2);
        if (one || two) turn.push_back(s.c.block.id);
      }
      for (body::JointName j : delegates) {
        const auto done = std::get<messages::ExecuteDone>(m.converse(
            j, actors::CycleStep::execute, messages::NetworkMessage(messages::AchieveContacts{interval, turn, r > 0})));
        progress(done.contacts);
        m.note_events(done.events);
      }
      if (r + 1 < rounds) {
        room_->publish_and_wait(figure_, pose(), Room::Moment::executed, r + 1);
        round_ = r + 1;
      }
    }
    round_ = 0;
    room_->publish_and_wait(figure_, pose(), Room::Moment::settled);
  }
  now_ = time + interval;
  // Blocks whose two places this figure moves: both delegates from the same state.
  for (State& s : states_) {
    if (!s.finished && simultaneous(s)) achieve_together(m, s, interval);
  }
  for (State& s : states_) judge(m, s, now_);
  // The weights are shared when a frame is recorded (Monitor::record_pose calls weigh(), after
  // step 5's balance): nothing reads them between frames.
}

}  // namespace labansim::monitor
