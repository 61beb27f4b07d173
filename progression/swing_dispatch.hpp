#pragma once
// §6 "the progression processor must determine a movement in advance of its actual starting
// time": each step's swing planned (swing_planner.hpp) when the last support sign beginning
// before its lift-off begins, and, when the joint processors can take it, dispatched to the
// swinging leg's ankle and end-of-foot processors as direction instructions: the ankle from
// the hip to the landing point with its clearance, the foot levelled and held
// (docs/progression.md, "Dispatching"). The swings they cannot foresee are left to Steps.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/due_cursor.hpp"
#include "progression/path_following.hpp"
#include "progression/registers.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_sign.hpp"
#include "progression/swing_planner.hpp"

namespace labansim::progression {

/// The plan's swings (by index into the plan's swings): planned in advance, and begun.
class SwingDispatch {
 public:
  /// Steers the pelvis through `support` when a planned swing asks for it.
  SwingDispatch(const ProgressionContext& context, const Stance& stance, SupportSign& support,
                const PathFollowing& paths);

  /// Plans every step's swing (not a jump's) whose issue time (plan_queries.hpp) has come by t
  /// and that is not planned yet; a swing the joint processors can take goes to `out` (the
  /// ankle's path from `now`, the foot levelled over its first quarter and held) and into
  /// `interpreted` with the sign it interprets.
  void dispatch_due(const Rational& t, actors::BodyPort& port, std::vector<messages::Dispatch>& out,
                    std::vector<InterpretedInstruction>& interpreted);
  /// The swings of the plan that lift by t and have not begun, in plan order, marked begun.
  std::vector<std::size_t> begin_due(const Rational& t);
  /// The planned swing of plan index i, forgotten here (it begins: steps.hpp keeps it);
  /// nullopt when it was not planned.
  std::optional<SwingState> take_planned(std::size_t i);
  /// The landings of the planned swings not begun yet turned by q about the vertical through
  /// `centre` (a turn the step takes).
  void turn_landings(const Vec3& centre, const Mat3& q);

 private:
  void dispatch(std::size_t i, actors::BodyPort& port, std::vector<messages::Dispatch>& out,
                std::vector<InterpretedInstruction>& interpreted);
  // The ankle's and the foot's direction instructions for the planned swing, sent.
  void send(const Swing& s, const PlannedSwing& p, actors::BodyPort& port,
            std::vector<messages::Dispatch>& out,
            std::vector<InterpretedInstruction>& interpreted) const;

  const ProgressionContext& context_;
  const Stance& stance_;
  SupportSign& support_;
  SwingPlanner planner_;
  std::map<std::size_t, SwingState> planned_;
  std::vector<bool> begun_;  // parallel to the plan's swings
  DueCursor issuing_;        // the swings by the time they are planned (plan_queries.hpp)
  DueCursor lifting_;        // the swings by their lift-off
  std::vector<std::size_t> waiting_;  // issued, their foot not in the stance yet (index order)
};

}  // namespace labansim::progression
