// §5.2 the monitor's judgement of each contact block: made or failed at its contact time,
// maintained or broken while it is maintained, released at its end, and the facing left short
// (docs/contacts.md, "Achievement": the judgement).
#include <algorithm>

#include "actors/contact_achievement.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"

#include "actors/log.hpp"

namespace labansim::monitor {

using body::Vec3;
using messages::Rational;
using messages::VirtualContact;
using Status = ContactRecord::Status;

void ContactProcessor::record(const State& s, Status status, const Rational& t, double d) {
  if (!s.owner) return;  // judged by every figure it touches, reported by contact 1's
  records_.push_back({status, t, s.c.block.id, s.c.name_1, s.c.name_2, d, s.c.block.lower_limit,
                      s.c.block.upper_limit, 0.0, std::nullopt});
  if (actors::log::enabled(actors::log::Level::debug))
    actors::log::write(actors::log::Level::debug,
                       messages::to_string(t) + ": contact " + std::to_string(s.c.block.id) +
                           " " + s.c.name_1 + " with " + s.c.name_2 + ": " +
                           std::string(name(status)) + " at distance " + std::to_string(d) +
                           " m (limits " + std::to_string(s.c.block.lower_limit) + ".." +
                           std::to_string(s.c.block.upper_limit) + ")");
}

void ContactProcessor::judge(Monitor& m, State& s, const Rational& end) {
  auto& b = s.c.block;
  if (s.finished || end < b.at) {
    if (!s.finished) b.duration_remaining = b.at - end;
    return;
  }
  b.duration_remaining = Rational(0);
  const double d = distance_now(m, s, Room::Moment::settled);
  b.current_distance = d;
  const bool within = d >= b.lower_limit - kAchievedSlack && d <= b.upper_limit + kAchievedSlack;
  if (!s.judged) {
    s.judged = true;
    s.made = within;
    s.max_distance = d;
    record(s, within ? Status::made : Status::failed, b.at, d);
    judge_facing(m, s, d, b.at);
    if (within && std::holds_alternative<VirtualContact::ObjectSource>(b.place_2.source)) {
      const Vec3 p1 = point_of(m, s, 1, Vec3(0.0), Room::Moment::settled);
      s.held = point_of(m, s, 2, p1, Room::Moment::settled);
    }
    // A sliding body place slides from now on (§5.2; docs/contacts.md).
    if (within && slides(s)) s.sliding = true;
    if (b.until && *b.until == b.at) {
      if (within) record(s, Status::released, b.at, d);
      s.finished = true;
      s.finished_at = end;
    } else if (!within && !b.until) {
      s.finished = true;
    }
    return;
  }
  s.max_distance = std::max(s.max_distance, d);
  // §5.2.3 "the maintenance process is exactly the same as that used to achieve the actual
  // contact": the facing is judged in each of its cycles too.
  if (b.until && s.c.maintain && end <= *b.until) judge_facing(m, s, d, end);
  if (b.until) {
    if (s.made && !within) {
      record(s, Status::broken, end, d);  // a maintained contact lost: reported, still pursued
      s.made = false;
    }
    if (end >= *b.until) {
      record(s, Status::maintained, *b.until, s.max_distance);
      record(s, Status::released, *b.until, d);
      s.finished = true;
      s.finished_at = end;
    }
  } else if (s.made && !within) {
    record(s, Status::broken, end, d);  // §5.2.2: "allowed to drift away naturally"
    s.finished = true;
  }
}

void ContactProcessor::judge_facing(Monitor& m, State& s, double d, const Rational& time) {
  // Only where a delegate faced in the cycle ending now (a surround's blocks do not face).
  if (!s.facing_left[0] && !s.facing_left[1]) return;
  const Vec3 p1 = point_of(m, s, 1, Vec3(0.0), Room::Moment::settled);
  const Vec3 p2 = point_of(m, s, 2, p1, Room::Moment::settled);
  const auto off =
      misfacing(s.c.block, p1, p2, direction_of(m, s, 1, Vec3(0.0), Room::Moment::settled),
                direction_of(m, s, 2, p1, Room::Moment::settled));
  if (!off) return;
  const double angle = *off;
  const bool short_now = angle > actors::kFacingTolerance;
  // In a maintenance, once for each run of cycles cut short (at its first cycle).
  const bool report = short_now && (time == s.c.block.at || !s.facing_short);
  s.facing_short = short_now;
  if (!report) return;
  // The limit of the place whose facing left the larger angle (place 1 on a tie).
  const std::size_t k = s.facing_left[1].value_or(0.0) > s.facing_left[0].value_or(0.0) ? 1 : 0;
  record(s, Status::facing_short, time, d);
  if (!s.owner) return;
  records_.back().angle = angle;
  records_.back().limit = s.facing_limit[k] ? s.facing_limit[k] : s.facing_limit[1 - k];
}

bool ContactProcessor::in_force(const State& s) const {
  // Made, and not yet released or broken (a contact released now is still listed now).
  return s.judged && s.made && (!s.finished || s.finished_at == now_);
}

}  // namespace labansim::monitor
