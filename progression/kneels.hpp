#pragma once
// Kneeling (§6.2 "unless a new supporting joint is indicated: for example, falling from feet
// onto hands"; §6.1 assumes the ankles are the support joints "to simplify the discussion"): a
// knee's sign brings the knee to the floor as a new support, the next sign of that leg's ankle
// rises back onto the foot (kneel.hpp reads them; docs/progression.md, "Kneeling").
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/kneel.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

/// One kneel as the processor moves it: the geometry fixed when it begins.
struct KneelState {
  KneelSign sign;
  bool begun = false, rising = false, done = false;
  std::optional<body::JointName> other;  ///< the other ankle while its foot supports
  Vec3 fwd{1, 0, 0}, centre0{0.0}, a0{0.0}, a1{0.0}, hip_rest{0.0}, centre_from_other{0.0};
  Mat3 f0{1.0}, f1{1.0};
  bool both = false;  ///< with the other knee at once: pivoting on the toes
  Vec3 left{0, 1, 0}, knee0{0.0}, toe{0.0}, thigh_dir0{0, 0, 1}, hip_from_centre{0.0};
  Mat3 thigh_turn{1.0};
  /// Where the rise sets the foot down: its spot, or below it, flat, when it was lifted.
  bool lifted = false;
  Vec3 a_end{0.0};
  Mat3 f_end{1.0};
  Vec3 shift{0.0};  ///< the hips' sideways shift at the bottom (one knee)
  double psi = 0, thigh = 0, shank = 0, lambda0 = 0, lambda1 = 0, beta0 = 0, beta1 = 0;
};

/// The kneels of the stream (ProgressionContext::kneels). Writes the kneeling leg's foot (free
/// from the kneel's start, planted again when the rise ends).
class Kneels {
 public:
  Kneels(const ProgressionContext& context, Stance& stance);

  /// Whether a kneel governs the body at t: from its start until its rise has ended (balance
  /// leaves it alone then).
  bool governs(const Rational& t) const;
  /// The cycle [t, t1): every kneel due begins (its contacts generated: the foot released, the
  /// knee and the toes made at its end), then each begun and not done moves the body, down over
  /// its sign and back up over its rise (their contacts then). True when a kneel governs the
  /// body this cycle (then nothing else moves it).
  bool kneel(const Rational& t, const Rational& t1, actors::BodyPort& port,
             std::vector<messages::GeneratedContact>& contacts);

 private:
  // The kneel's geometry from the body as it is.
  void begin(KneelState& k, actors::BodyPort& port);
  // After a step the kneeling leg may be free, lifted beside the other: the kneel then starts
  // from the leg standing straight below its hip (its knee there is returned).
  Vec3 start_from_lifted(KneelState& k, const Leg& leg, const Mat3& stance, actors::BodyPort& port);
  // Both knees at once: the lower leg about the toe sphere's centre, the thigh leaning back.
  void begin_both(KneelState& k, const Leg& leg, const Vec3& hip_now, double thigh,
                  actors::BodyPort& port);
  // One knee, the other leg standing on its foot: the hips go down and back along it.
  void lean_on(KneelState& k, body::JointName other, const Vec3& hip_now, double thigh,
               double knee_z, actors::BodyPort& port);
  // The centre hip at s of the way down (0 standing, 1 kneeling).
  Vec3 hip_at(const KneelState& k, double s) const;
  // The body at s of the way down, going down or rising.
  void pose(const KneelState& k, double s, bool rising, actors::BodyPort& port);

  const ProgressionContext& context_;
  Stance& stance_;
  std::vector<KneelState> kneels_;
};

}  // namespace labansim::progression
