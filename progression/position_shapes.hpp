#pragma once
// §6.1 "A shape description of the position kind must describe the relative positions of support
// joints. This position is assumed by a process similar to that presented in Section 4.2.1": the
// whole body's shapes of the position kind (shape_positions.hpp), each assumed by a step of one
// foot while the other supports, in three phases: the weight over the staying foot (which pivots
// on its heel to its turn), the moving foot lifted, carried and set down on its place, the centre
// of gravity between the feet (docs/progression.md, "Shapes of the position kind").
#include <cstddef>
#include <map>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/shape_positions.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

/// The position shapes begun, by index into the whole body's instructions, and the contacts
/// they generate. Writes the feet (the staying foot's pivot, the moving foot's lift-off) and
/// starts the moving foot's swing (Steps), which Steps lands.
class PositionShapes {
 public:
  PositionShapes(const ProgressionContext& context, Stance& stance, Steps& steps,
                 const SupportLevels& levels);

  /// The times of every position shape's phases that must fall on cycles (lift, land).
  void times(std::vector<Rational>& out) const;
  /// Each position shape begun by t is read once: what cannot be assumed (places the validator
  /// refuses, a plan that lifts a foot during it, crossed places, a hip twist before it, other
  /// supports than the two ankles) is reported as a `limit` event (id 0: the processor numbers
  /// its events) and refused.
  void check(const Rational& t, std::vector<messages::InstructionEvent>& events);
  /// The cycle [t, t1) inside a position shape not refused, when `free` (no flight, no active
  /// support sign): begins it (a refusal found then is reported), begins each phase, moves the
  /// body, keeps the staying foot flat. True when it moved the body (then nothing else does).
  bool assume(const Rational& t, const Rational& t1, actors::BodyPort& port,
              std::vector<messages::InstructionEvent>& events, bool free);
  /// The contacts generated since the last call (the moving foot's release and make).
  std::vector<messages::GeneratedContact> take_contacts();

 private:
  // Which foot moves, the places, the staying foot's pivot, the checks against each other.
  void begin(PositionShape& ps, actors::BodyPort& port);
  // A phase begins: where the centre of gravity and the hip go over it, the lift-off, the
  // report of a landing short of its place.
  void begin_phase(PositionShape& ps, int phase, actors::BodyPort& port,
                   std::vector<messages::InstructionEvent>& events);
  // The centre hip's height at the phase's end, and the lowest it may sink.
  void phase_height(PositionShape& ps, int phase, actors::BodyPort& port) const;
  // The moving foot's swing from its pose (or where it is, already lifted) to its place.
  void lift_off(const PositionShape& ps, actors::BodyPort& port);
  // The body translated so that the centre of gravity is over `c` and the centre hip at
  // `height`, the feet placed again, a few rounds (as SupportSign::settle).
  void settle_at(const Vec3& c, double height, const Rational& t1, actors::BodyPort& port);
  // Whether the staying foot stands flat (or on its ball by its own rise).
  bool staying_flat(const Foot& staying, actors::BodyPort& port) const;

  const ProgressionContext& context_;
  Stance& stance_;
  Steps& steps_;
  const SupportLevels& levels_;
  std::map<std::size_t, PositionShape> positions_;
  std::vector<messages::GeneratedContact> contacts_;
};

}  // namespace labansim::progression
