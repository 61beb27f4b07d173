#pragma once
// §4.2.1 the twist of the hips between fixed feet: "a twist of the center hip with respect to
// the (fixed) foot positions on the floor ... a line connecting the left and right hips is
// rotated; and the positions of the knees are computed based on the hip and ankle locations"
// (docs/progression.md, "The twist of the hips between fixed feet").
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

/// The hip twist in progress (ProgressionContext::hip_twists).
class HipTwists {
 public:
  HipTwists(const ProgressionContext& context, const Stance& stance, const Steps& steps,
            const SupportLevels& levels);

  /// The cycle [t, t + interval) of the first hip twist active at t: its whole twist fixed when
  /// it begins (a revolution about the vertical, `absolute` from the room's front; a facing
  /// sign as the whole body's is read), done evenly over the sign about the vertical through
  /// the supporting ankle (one foot supports) or the centre hip; when the legs cannot take the
  /// cycle's part, the largest part they take (by halving), and a `limit` event (id 0: the
  /// processor numbers its events) the first time, with the limit met and what is left undone.
  void twist(const Rational& t, const Rational& interval, actors::BodyPort& port,
             std::vector<messages::InstructionEvent>& events);

 private:
  // The twist's whole amount (radians about +Z) as the body is when it begins.
  double amount_of(const HipTwist& h, actors::BodyPort& port) const;
  // The planted feet not in a swing.
  std::vector<const Foot*> supporting() const;
  // Turns the hips by `a` about the vertical through `centre` and re-places the supporting legs;
  // nullopt when they all reach their feet, else (undone again) the residual and the limit met.
  std::optional<std::pair<double, std::optional<body::LimitHit>>> twist_by(double a,
                                                                           const Vec3& centre,
                                                                           actors::BodyPort& port);
  // Which limit binds for the supporting legs (the MOVE of an ankle, else a foot's turn back to
  // its frame), tried through the port.
  std::optional<body::LimitHit> limit_met(const std::vector<const Foot*>& supports,
                                          actors::BodyPort& port);

  const ProgressionContext& context_;
  const Stance& stance_;
  const Steps& steps_;
  const SupportLevels& levels_;
  std::optional<std::size_t> twisting_;  // index into the hip twists
  double amount_ = 0;                    // the sign's whole twist (radians, about +Z)
  double done_ = 0;                      // how much of it is done
  bool reported_ = false;                // its limit reported
};

}  // namespace labansim::progression
