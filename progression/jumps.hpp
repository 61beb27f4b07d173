#pragma once
// §6 jumps: "if no other support joint has a direction sign during this gap, then the result is
// jump". From take-off to landing the centre of gravity flies a ballistic path: its horizontal
// displacement grows linearly in time (the jump's travel: the direction of the support signs
// that land it, Labanotation's jump forward), its height as z0 + g τ (T − τ) / 2; a landing at
// high level comes down on the balls of the feet (docs/progression.md, "Travelling jumps").
#include <map>
#include <optional>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

/// One jump in the air, from its take-off to its landing.
struct Flight {
  Rational lift{0}, land{0};
  Vec3 c{0.0};       ///< the centre of gravity's floor point at the take-off
  double z0 = 0;     ///< the centre hip's height at the take-off
  Vec3 travel{0.0};  ///< the jump's horizontal displacement (none: on the spot)
  /// A landing at high level: the hip's height at the landing, the centre hip at the take-off,
  /// and each foot from its pose at the take-off to its raised pose at the landing.
  double z1 = 0;
  Vec3 hip0{0.0};
  struct Landing {
    Vec3 p0{0.0}, p1{0.0};
    Mat3 f0{1.0}, f1{1.0};
    double rise = 0;
  };
  std::map<body::JointName, Landing> feet{};
};

/// Where the body is at a time of its flight.
struct Ballistic {
  Vec3 centre{0.0};  ///< the centre of gravity's floor point
  double hip = 0;    ///< the centre hip's height
  double done = 0;   ///< the fraction of the flight done (0 at the take-off, 1 at the landing)
};

/// The flight of the jump in the air, if any. Writes the feet at the landing and in a turn.
class Jumps {
 public:
  Jumps(const ProgressionContext& context, Stance& stance);

  const std::optional<Flight>& flight() const { return flight_; }
  /// Whether a flight has taken off by t (and not yet landed: land_due resets it).
  bool flying(const Rational& t) const { return flight_ && flight_->lift <= t; }
  /// Whether the body is in the air at t: lift <= t < land.
  bool in_air(const Rational& t) const {
    return flight_ && flight_->lift <= t && t < flight_->land;
  }
  /// The jump swing `s` (kind jump) lifts: the flight begins from the body as it is, unless one
  /// with the same take-off flies already (the other foot's swing of the same jump).
  void take_off(const Swing& s, actors::BodyPort& port);
  /// The flight landed by t: every foot of its jump planted again on its spot moved by the
  /// travel, on the ball of the foot at a high landing; then no flight.
  void land_due(const Rational& t);
  /// The body's place at t1 of the flight (flying(t) must hold).
  Ballistic ballistic(const Rational& t1) const;
  /// The feet of a high landing at `done` of the flight: carried with the body and drawn to
  /// their raised landing pose (smoothstep), the foot turning likewise.
  void fly_feet(double done, actors::BodyPort& port);
  /// A turn in the air: the body turns rigidly by `delta` about the vertical through its centre
  /// of gravity; the feet's spots and the landing poses turn with it about the flight's path
  /// (the travel, read at the take-off, is kept). Nothing without a flight.
  void turn_in_air(double delta, actors::BodyPort& port);

 private:
  // The mean displacement of the signs that land the jump at `land`.
  Vec3 jump_travel(const Rational& land, actors::BodyPort& port) const;
  // The landing poses of the feet whose landing sign is high, and the hip's height there.
  void plan_landing(actors::BodyPort& port);

  const ProgressionContext& context_;
  Stance& stance_;
  std::optional<Flight> flight_;
};

}  // namespace labansim::progression
