#include "actors/contact_facing_point.hpp"

#include <algorithm>
#include <iterator>
#include <optional>
#include <vector>

#include "actors/contact_achievement.hpp"
#include "actors/contact_facing.hpp"

namespace labansim::actors {

using body::Vec3;

namespace {

// What a trial's rounds had done after one round.
struct Round {
  double angle = 0;                     // left between the contact direction and the goal (radians)
  double off = 0;                       // the point's distance from its target (m)
  std::size_t steps = 0;                // the primitives applied so far (the trial's journal)
  std::optional<body::LimitHit> limit;  // the last limit the facing met so far
  StepReport report;                    // what those primitives reported
};

// One trial on a private copy of `snapshot`: kTrialRounds rounds of the facing with the search
// (the first by `fraction`), each followed by the MOVE of the point to `target`; the
// primitives written to `journal`.
std::vector<Round> trial(const body::BodyDataBase& snapshot, body::JointName joint,
                         body::JointName fixed_end, const ContactChain& chain,
                         const messages::VirtualContact& own, const Vec3& goal, const Vec3& target,
                         double fraction, std::vector<messages::Mutation>& journal) {
  body::BodyDataBase db = snapshot;
  DirectBodyPort copy(db);
  copy.journal = &journal;
  StepReport report;
  std::optional<body::LimitHit> limit;
  std::vector<Round> rounds;
  for (int k = 0; k < kTrialRounds; ++k) {
    const std::size_t before = report.limits.size();
    face_contact(copy, own, fixed_end, goal, k == 0 ? fraction : 1.0, true, true, report);
    if (report.limits.size() > before) limit = report.limits.back();
    move_contact_point(copy, joint, chain, own, target, report);
    rounds.push_back({body::angle_between(*contact_direction(copy, own), goal),
                      glm::length(contact_point(copy, own) - target), journal.size(), limit,
                      report});
  }
  return rounds;
}

// `from`'s primitives folded into `into`, as adding each of their results in turn would.
void fold(StepReport& into, const StepReport& from) {
  into.primitives += from.primitives;
  into.completed = into.completed && from.completed;
  into.limits.insert(into.limits.end(), from.limits.begin(), from.limits.end());
  into.refusals.insert(into.refusals.end(), from.refusals.begin(), from.refusals.end());
  into.residual = std::max(into.residual, from.residual);
  into.transmitted_to.insert(into.transmitted_to.end(), from.transmitted_to.begin(),
                             from.transmitted_to.end());
}

}  // namespace

void face_with_point(BodyPort& port, body::JointName joint, body::JointName fixed_end,
                     const ContactChain& chain, const messages::VirtualContact& own,
                     const Vec3& goal, const Vec3& target, StepReport& report,
                     messages::ContactProgress& out) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&own.source);
  const auto direction = contact_direction(port, own);
  if (b == nullptr || !direction) return;
  if (!port.rooting().in_subtree(port.segment(b->which).proximal, chain.whole)) return;
  const double left = body::angle_between(*direction, goal);
  const double allowed = std::max(glm::length(contact_point(port, own) - target), kPointHeld);
  double best_left = left - kTrialGain;
  std::optional<Round> best;
  std::vector<messages::Mutation> best_steps;
  const std::shared_ptr<const body::BodyDataBase> snapshot = port.snapshot();
  for (const double fraction : kTrialFractions) {
    std::vector<messages::Mutation> journal;
    for (Round& r :
         trial(*snapshot, joint, fixed_end, chain, own, goal, target, fraction, journal)) {
      if (!(r.off <= allowed && r.angle < best_left)) continue;
      best_left = r.angle;
      best_steps.assign(journal.begin(), journal.begin() + static_cast<std::ptrdiff_t>(r.steps));
      best = std::move(r);
    }
  }
  if (!best) return;
  port.apply(std::move(best_steps));
  fold(report, best->report);
  out.facing_left = best->angle;
  out.facing_limit = best->limit;
}

}  // namespace labansim::actors
