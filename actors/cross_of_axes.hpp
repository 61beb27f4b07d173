#pragma once
// §2.2.1 placement modifiers as §4.1.1 systems of reference (body::Reference), and the cross a
// joint processor keeps between instructions (§2.4).
#include <optional>
#include <string>

#include "actors/body_port.hpp"
#include "actors/registers.hpp"
#include "messages/placement_modifier.hpp"
#include "messages/program.hpp"

namespace labansim::actors {

/// The cross of axes a processor holds. §2.4: "the absence of further placement modifiers
/// indicates that current description of the cross of axes is to be maintained".
struct ProcessorCross {
  ProcessorCross() = default;
  ProcessorCross(body::Reference r, bool default_cross)
      : reference(std::move(r)), is_default(default_cross) {}

  body::Reference reference;
  /// True while the processor has had no placement modifier: its default cross then follows
  /// the fixed end of each instruction (docs/execution.md).
  bool is_default = true;
  /// §4.1.1 "the tangent to the current path (given as a vector in the plane of the floor)":
  /// the horizontal room direction in which the processor's joint travels at the end of the
  /// path of the last direction sign it interpreted that has one (nullopt before any; a path
  /// without a horizontal tangent leaves it as it was). Our reading, docs/execution.md.
  std::optional<body::Vec3> path_tangent;
};

/// The tangent a direction sign's path has where it ends, in its cross (zero when it has
/// none: a hold, a position already reached): straight paths their chord, a radial path (NVRI
/// about `axis` = current x destination) `axis x destination`, a movement its `toward`.
body::Vec3 end_tangent(const DirectionRegisters& r);

/// Records `r`'s end tangent (room, horizontal) in `cross.path_tangent` when it has one.
void record_path_tangent(const DirectionRegisters& r, const body::Frame& frame,
                         ProcessorCross& cross);

/// Our default cross (the paper leaves it to "a default associated with the joint
/// processor"): origin at the fixed end, up against gravity (room +Z), forward the stance's
/// line of direction (the whole_body segment's X) made horizontal. The §2.2.1 example's
/// gravity-aligned cross.
body::Reference default_cross(body::JointName fixed_end);

/// A processor's initial ProcessorCross.
ProcessorCross initial_cross(body::JointName fixed_end);

/// The reference a placement modifier describes. Origin: a joint; a surface point (on the
/// bone, as a local vector of the containing segment, so that it moves with the body); whole
/// body: the fixed end; an external direction description: the room point 1 m from the room
/// origin in that direction (the cube point normalised, or the origin for (place; middle;
/// place)); whole room: the room origin. Axes: right-left is the reference's left, low-high
/// its up, backward-forward its forward; space = the room vector from the first description's
/// point to the second's; body = from joint to joint; perpendicular = the surface's outward
/// direction (local to its segment); line of direction = the stance's forward, or with the
/// tangent flag `path_tangent` (the processor's current path, ProcessorCross) when there is
/// one, as a §4.1.1 `tangent` direction fixed at interpretation. Fewer than two axes are
/// completed from the default cross (up first). nullopt with `why` when the description has
/// no usable axis.
std::optional<body::Reference> cross_from_placement(
    const messages::PlacementModifier& p, body::JointName fixed_end, BodyPort& port,
    messages::CoordinateConvention convention, std::string* why = nullptr,
    const std::optional<body::Vec3>& path_tangent = std::nullopt);

/// The cross an instruction uses: its placement modifier's, else the processor's current one
/// (its default following `fixed_end`). Updates `current` to what the processor keeps.
std::optional<body::Reference> cross_for(const messages::OptionalBox<messages::PlacementModifier>& p,
                                         ProcessorCross& current, body::JointName fixed_end,
                                         BodyPort& port, messages::CoordinateConvention convention,
                                         std::string* why = nullptr);

}  // namespace labansim::actors
