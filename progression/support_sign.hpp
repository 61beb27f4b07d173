#pragma once
// §6.1 the active support sign: its interpretation when it begins (the centre of gravity's path
// from where it is to the sign's displacement, or over the supporting foot when nothing
// follows, §2.4) and each cycle the body on that path. Assumption 1: "the virtual leg from the
// support point to the center of gravity rotates with constant angular velocity": θ linear in
// time, sin θ = (c − ankle)·d̂ / R, the hip held at R from the planted ankle
// (docs/progression.md, "Support movements").
#include <cstddef>
#include <optional>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/path_following.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

/// The interpretation of the active support sign.
struct Active {
  std::size_t sign = 0;  ///< plan index
  Rational start{0}, end{0};
  body::JointName joint = body::JointName::left_ankle;
  /// The centre of gravity's floor points at the start and the end, the planted ankle, and the
  /// unit horizontal direction of the path.
  Vec3 c0{0.0}, c1{0.0}, pivot{0.0}, along{1, 0, 0};
  /// sin θ and θ at the start and the end; the hip's offset from the pendulum's height at the
  /// start, blended out over the sign.
  double s0 = 0, s1 = 0, theta0 = 0, theta1 = 0, z_offset = 0;
};

/// While a dispatched swing is in the air on its way to a landing, the pelvis is drawn from
/// where the centre of gravity's path puts it toward that path `offset` as when the swing was
/// dispatched, reaching it at the landing, so that the hip is then where the ankle processor's
/// instruction was computed for (docs/progression.md, "Dispatching").
struct Steer {
  Vec3 offset{0.0};
  Rational from{0}, until{0};
};

/// The active support sign and the steering of the pelvis.
class SupportSign {
 public:
  SupportSign(const ProgressionContext& context, const Stance& stance, Steps& steps,
              const SupportLevels& levels, const PathFollowing& paths);

  const std::optional<Active>& active() const { return active_; }
  /// The active sign at t is the latest begun that has not ended: interpreted when it begins
  /// (none when the sign has no direction sign or its joint no foot); none between signs.
  void update(const Rational& t, actors::BodyPort& port);
  /// The cycle's movement at t1 on the active sign's path (active() must hold): θ at the time's
  /// fraction of the sign, the centre of gravity at w = (sin θ − s0)/(s1 − s0) of its chord.
  void move_along(const Rational& t1, actors::BodyPort& port);
  /// Moves the body so that its centre of gravity's floor point is at `c`, and the hip of
  /// `hip_joint` at the active sign's pendulum height over its planted ankle plus `z_offset`
  /// (at most what the legs reach across during a side step), or, for the centre hip (a
  /// flight), at the height `z_offset`; each round the feet placed again (Steps::place_feet),
  /// five rounds at most (the legs shift the centre of gravity).
  void settle(const Rational& t, const Vec3& c, body::JointName hip_joint, double z_offset,
              actors::BodyPort& port);
  /// At the start (§2.4 "in the midst of the walk"): the supporting leg of sign k at its reach
  /// over its new spot, the hip at the pendulum's height there; then no active sign.
  void stand_on(std::size_t k, body::JointName joint, const Vec3& pivot, const Rational& t,
                const Vec3& c, actors::BodyPort& port);
  /// The active sign's path and planted ankle turned by q about the vertical through `centre`
  /// (a turn the step takes).
  void turn_path(const Vec3& centre, const Mat3& q);
  /// The active sign's planted ankle turned by q about the vertical through `centre` (the
  /// supporting foot's pivot under a shape path).
  void turn_pivot(const Vec3& centre, const Mat3& q);
  /// Steers the pelvis (SwingDispatch), until a swing lands (stop_steering).
  void steer(const Steer& s) { steer_ = s; }
  void stop_steering() { steer_.reset(); }

 private:
  void begin(std::size_t k, actors::BodyPort& port);
  // The lowest height the hip of `hip_joint`, moved by `d`, may have for each leg to reach its
  // foot across while stepping to the side (side_steps.hpp); no limit otherwise.
  double reach_across(const Rational& t, body::JointName hip_joint, const Vec3& d,
                      actors::BodyPort& port) const;

  const ProgressionContext& context_;
  const Stance& stance_;
  Steps& steps_;
  const SupportLevels& levels_;
  const PathFollowing& paths_;
  std::optional<Active> active_;
  std::optional<Steer> steer_;
};

}  // namespace labansim::progression
