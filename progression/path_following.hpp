#pragma once
// §6.1 "When the shape description is a movement, it defines the (approximate) path of the
// center of gravity": the whole body's shape paths laid on the floor as they begin, the support
// signs under each as steps whose midpoints lie on it (Figure 6.1), and each cycle the body's
// facing and rise along the path (docs/progression.md, "Shape paths", "Paths that rise").
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/shape_paths.hpp"
#include "progression/stance.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

struct Active;

/// The laid paths and the steps under them.
class PathFollowing {
 public:
  PathFollowing(const ProgressionContext& context, const Stance& stance,
                const SupportLevels& levels);

  /// Lays every whole-body shape of the movement kind begun by t and not laid yet, from the
  /// centre of gravity and the stance as they are, and chains the support signs beginning within
  /// it (each from where the last one ended, its length the sign's step length, its midpoint on
  /// the path), their facings turning steadily between midpoints.
  void lay(const Rational& t, actors::BodyPort& port);
  /// The step of support sign `sign` (plan index) under a path; null when it is not under one.
  const PathStep* step(std::size_t sign) const;
  /// The cycle [t, t1) under a path: the centre of gravity's rise where it is along its step
  /// (the pendulum's parameter of `active` when it is that step's sign), and the whole body
  /// turned about the vertical through the centre of gravity to the step's facing at t1 plus
  /// the turns the steps took (added_turn). Nothing when no sign under a path is active.
  void follow(const Rational& t, const Rational& t1, actors::BodyPort& port,
              const std::optional<Active>& active);
  /// The centre of gravity's rise by the path's z (metres; held after the path).
  double rise() const { return rise_; }
  /// The rise at `w` of the step `ps` (0 at its start, 1 at its end), within the legs' reach:
  /// down to the low level's bend, up to the high level's rise.
  double rise_at(const PathStep& ps, double w) const;
  /// The turns taken by steps under a path (radians), added to its facing.
  double added_turn() const { return turn_; }
  /// A turn a step under a path takes (turns.hpp): added to the path's facing.
  void add_turn(double delta) { turn_ += delta; }
  /// Where a foot lands under a path: its offset from the step's midpoint, in the step's
  /// facing, its part along the chord laid along the path (the foot's station), the rest across
  /// the path's tangent there (side steps put both feet on the path, forward steps either side).
  Vec3 landing(const PathStep& ps, const Vec3& offset) const;

 private:
  // The support signs under the path `index` (laid in `stance`) as its steps, in order.
  std::vector<std::size_t> lay_steps(std::size_t index, const Mat3& stance, actors::BodyPort& port);
  // The facings of the steps `chain` from the stance's: each turns from the mean of its and the
  // previous step's facing to the mean of its and the next one's.
  void face_steps(const std::vector<std::size_t>& chain, const Mat3& stance);

  const ProgressionContext& context_;
  const Stance& stance_;
  const SupportLevels& levels_;
  std::vector<LaidPath> paths_;
  std::map<std::size_t, PathStep> steps_;  // by plan sign: the steps a path laid
  std::vector<bool> laid_;                      // parallel to the whole body's instructions
  double rise_ = 0;
  double turn_ = 0;
};

}  // namespace labansim::progression
