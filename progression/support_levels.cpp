#include "progression/support_levels.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

messages::Level support_level(const messages::DirectionSign& d) {
  if (const auto* t = std::get_if<messages::CoordinateTriple>(&d.direction)) return t->level;
  const auto& m = std::get<messages::ModifiedCoordinateTriple>(d.direction);
  return m.head ? m.head->level : messages::Level::middle;
}

SupportLevels::SupportLevels(const ProgressionContext& context, Stance& stance)
    : context_(context), stance_(stance) {}

double SupportLevels::support_radius() const {
  return (level_reach_ > 0 ? level_reach_ : context_.options.support_reach) * context_.figure.reach;
}

double SupportLevels::high_lift() const {
  if (stance_.feet().empty()) return 0.0;
  const Foot& f = stance_.feet().begin()->second;
  return raised_ankle(f, context_.options.high_rise).z - f.spot.z;
}

void SupportLevels::update(const Rational& t, const Rational& t1) {
  if (level_reach_ <= 0) level_reach_ = context_.options.support_reach;
  // Each support sign moves to its level over its duration (smoothstep, chosen) from where the
  // previous one left it; the level holds after the sign until the next one changes it.
  auto progress_in = [&](const SignInterval& s) {
    const Rational d = s.end - s.start;
    return d > Rational(0) ? smoothstep(std::clamp(to_double((t1 - s.start) / d), 0.0, 1.0)) : 1.0;
  };
  std::optional<std::size_t> latest;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    if (context_.plan.signs[k].start <= t && context_.sign_at(k) &&
        stance_.feet().count(context_.plan.signs[k].joint))
      latest = k;
  }
  if (latest) {
    if (level_sign_ != latest) {
      level_sign_ = latest;
      level_from_ = level_reach_;
    }
    const messages::Level l = support_level(*context_.sign_at(*latest));
    const double target =
        l == messages::Level::low ? context_.options.low_reach : context_.options.support_reach;
    level_reach_ = level_from_ + (target - level_from_) * progress_in(context_.plan.signs[*latest]);
  }
  // High: the heel of each foot whose own latest sign is high lifts. A foot in the air has the
  // lift its swing gives it: a step lands on the ball of the foot when its sign is high
  // (begin_swing), a jump lands flat and its sign lifts it.
  for (auto& [ankle, f] : stance_.feet()) {
    if (!f.planted) continue;
    std::optional<std::size_t> own;
    for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
      if (context_.plan.signs[k].joint == ankle && context_.plan.signs[k].start <= t &&
          context_.sign_at(k))
        own = k;
    }
    if (!own) continue;
    if (f.level_sign != own) {
      f.level_sign = own;
      f.rise_from = f.rise;
    }
    const double target = support_level(*context_.sign_at(*own)) == messages::Level::high
                              ? context_.options.high_rise
                              : 0.0;
    f.rise = f.rise_from + (target - f.rise_from) * progress_in(context_.plan.signs[*own]);
    f.rise = std::max(f.rise, take_off_rise(ankle, *own, t1));
  }
}

double SupportLevels::take_off_rise(JointName ankle, std::size_t present,
                                    const Rational& t1) const {
  // A jump that lands at high level takes off from the balls of the feet (chosen; Labanotation
  // writes the level on the landing support): the heel lifts to high_rise about the toe sphere
  // over §6.1's preparation phase (assumption 2: a fixed fraction of the previous direction
  // sign) before the lift-off, so that the toe sphere is the last to leave the floor.
  for (const auto& s : context_.plan.swings) {
    if (s.joint != ankle || s.kind != Between::jump || !s.land || s.lift < t1) continue;
    bool high = false;
    for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
      high = high ||
             (context_.plan.signs[k].joint == ankle && context_.plan.signs[k].start == *s.land &&
              context_.sign_at(k) && support_level(*context_.sign_at(k)) == messages::Level::high);
    }
    if (!high) return 0.0;
    const SignInterval& sg = context_.plan.signs[present];
    const Rational prep = context_.options.preparation * (sg.end - sg.start);
    const Rational from = s.lift - prep;
    if (prep <= Rational(0) || t1 <= from) return 0.0;
    return context_.options.high_rise *
           smoothstep(std::clamp(to_double((t1 - from) / prep), 0.0, 1.0));
  }
  return 0.0;
}

}  // namespace labansim::progression
