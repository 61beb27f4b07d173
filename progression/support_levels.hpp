#pragma once
// The level of a support sign (Labanotation; the paper's triples carry it, §2.2.1): low bends
// the legs, the centre of gravity lowered; middle is the normal, nearly straight legs; high
// stands on the balls of the feet, the heels lifted (docs/progression.md, "Support levels").
#include <cstddef>
#include <optional>

#include "body/skeleton.hpp"
#include "messages/instructions.hpp"
#include "progression/context.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

/// The level of a support sign's triple (a modified triple without head: middle).
messages::Level support_level(const messages::DirectionSign& d);

/// The body's support level and each planted foot's heel lift: each support sign moves to its
/// level over its duration (smoothstep, chosen) from where the previous one left it, and the
/// level holds until the next sign changes it.
class SupportLevels {
 public:
  /// Writes the feet's `rise`, `rise_from` and `level_sign` (update).
  SupportLevels(const ProgressionContext& context, Stance& stance);

  /// The hip-to-ankle distance of a supporting leg at the level now (metres): the level's
  /// fraction of thigh + shank, support_reach before the first update.
  double support_radius() const;
  /// How far an ankle rises at high level (the first foot's, raised by high_rise; metres).
  double high_lift() const;
  /// The level at t1 of the latest support sign begun by t, and the heel lift at t1 of each
  /// planted foot whose own latest sign is high (or whose next swing is a jump landing high:
  /// it takes off from the balls of the feet over the preparation phase).
  void update(const Rational& t, const Rational& t1);

 private:
  // The heel's lift at t1 of a foot whose next swing is a jump landing at high level.
  double take_off_rise(body::JointName ankle, std::size_t present, const Rational& t1) const;

  const ProgressionContext& context_;
  Stance& stance_;
  double level_reach_ = 0;  // the body's support level now: hip to ankle / (thigh + shank)
  double level_from_ = 0;   // that when the latest support sign began
  std::optional<std::size_t> level_sign_;
};

}  // namespace labansim::progression
