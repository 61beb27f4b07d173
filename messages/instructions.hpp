#pragma once
// The joint processors' instructions: §2.2.1 direction signs, §2.2.2 revolution signs, §2.2.3
// facing signs, §2.2.5 shape descriptions, and §2.3's null instruction (a rest).
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "messages/direction_description.hpp"
#include "messages/optional_box.hpp"
#include "messages/placement_modifier.hpp"

namespace labansim::messages {

/// §2.2.1 `deviation description = (duration: rational; direction: direction description;
/// degree: (greater, normal, lesser))`: a slight displacement from the unmodified direction.
struct DeviationDescription {
  Rational duration{1};
  DirectionDescription direction;
  Degree degree = Degree::normal;

  bool operator==(const DeviationDescription&) const = default;
};

/// §2.2.1 `inclusion = (delay: rational; part list: powerset joint name; degree: ...)`. The
/// powerset is kept in written order; the validator rejects a joint listed twice.
struct Inclusion {
  Rational delay{0};
  std::vector<JointName> part_list;
  Degree degree = Degree::normal;

  bool operator==(const Inclusion&) const = default;
};

/// A joint or a surface: the elements of leading / following.
using JointOrSurface = std::variant<JointName, Surface>;

/// §2.2.1 intermediate joints kinds.
struct Leading {
  std::vector<JointOrSurface> parts;
  bool operator==(const Leading&) const = default;
};
struct Following {
  std::vector<JointOrSurface> parts;
  bool operator==(const Following&) const = default;
};
/// Sequential use of body parts, proximal to distal (outward) or back (inward), optionally in
/// a direction.
struct Outward {
  std::optional<CoordinateTriple> direction;
  bool operator==(const Outward&) const = default;
};
struct Inward {
  std::optional<CoordinateTriple> direction;
  bool operator==(const Inward&) const = default;
};
struct Guidance {
  Surface surface;
  bool operator==(const Guidance&) const = default;
};

/// §2.2.1 `intermediate joints = (delay: rational; kind: (leading, following, outward, inward,
/// guidance))`.
struct IntermediateJoints {
  Rational delay{0};
  std::variant<Leading, Following, Outward, Inward, Guidance> kind;

  bool operator==(const IntermediateJoints&) const = default;
};

/// §2.2.1 `modifiers: powerset direction modifiers` with `direction modifiers = (placement
/// modifier, sequence deviation description, sequence inclusion, sequence intermediate
/// joints)`. An absent member and an empty sequence are the same thing here.
struct DirectionModifiers {
  OptionalBox<PlacementModifier> placement;
  std::vector<DeviationDescription> deviations;
  std::vector<Inclusion> inclusions;
  std::vector<IntermediateJoints> intermediate_joints;

  bool operator==(const DirectionModifiers&) const = default;
};

/// §2.2.1 `direction signs = (duration: rational; direction: direction description; proximal
/// joint: joint name; kind: (position, movement); modifiers: powerset direction modifiers)`.
struct DirectionSign {
  Rational duration{1};
  DirectionDescription direction;
  JointName proximal_joint = JointName::center_hip;
  DescriptionKind kind = DescriptionKind::position;
  DirectionModifiers modifiers;

  bool operator==(const DirectionSign&) const = default;
};

/// §2.2.2 revolution quantity `sign: (clockwise, counterclockwise)`.
enum class RevolutionSense : std::uint8_t { clockwise, counterclockwise };
/// §2.2.2 revolution quantity `origin: (current, stance, absolute)`.
enum class RevolutionOrigin : std::uint8_t { current, stance, absolute };
/// §2.2.2 `kind: (twist, rotate)`.
enum class RevolutionKind : std::uint8_t { twist, rotate };

/// §2.2.2 `revolution quantity = (sign; magnitude: rational; origin)`: sign-magnitude form,
/// magnitude a rational number of full revolutions.
struct RevolutionQuantity {
  RevolutionSense sign = RevolutionSense::clockwise;
  Rational magnitude{0};
  RevolutionOrigin origin = RevolutionOrigin::current;

  bool operator==(const RevolutionQuantity&) const = default;
};

/// §2.2.2 `axis: (direction description, segment)`.
using RevolutionAxis = std::variant<DirectionDescription, Segment>;

/// §2.2.2 `revolution signs = (duration; proximal joint; axis; amount: revolution quantity;
/// kind: (twist, rotate); modifier: (placement modifier, nil))`.
struct RevolutionSign {
  Rational duration{1};
  JointName proximal_joint = JointName::center_hip;
  RevolutionAxis axis;
  RevolutionQuantity amount;
  RevolutionKind kind = RevolutionKind::rotate;
  OptionalBox<PlacementModifier> modifier;

  bool operator==(const RevolutionSign&) const = default;
};

/// §2.2.3 `facing signs = (duration: rational; area: surface; direction: direction
/// description; modifier: (placement modifier, nil))`.
struct FacingSign {
  Rational duration{1};
  Surface area;
  DirectionDescription direction;
  OptionalBox<PlacementModifier> modifier;

  bool operator==(const FacingSign&) const = default;
};

/// §2.2.5 `vector = (x: real; y: real; z: real)`: the only reals of the instruction language.
struct Vector {
  double x = 0;
  double y = 0;
  double z = 0;

  bool operator==(const Vector&) const = default;
};

/// §2.2.5 `shape descriptions = (duration; proximal joint; path: sequence vector; kind:
/// (position, movement); modifier: (placement modifier, nil))`.
struct ShapeDescription {
  Rational duration{1};
  JointName proximal_joint = JointName::center_hip;
  std::vector<Vector> path;
  DescriptionKind kind = DescriptionKind::position;
  OptionalBox<PlacementModifier> modifier;

  bool operator==(const ShapeDescription&) const = default;
};

/// §2.3: "the absence of movement must be explicitly represented by a 'null' instruction
/// (analogous to a rest in music notation)".
struct NullInstruction {
  Rational duration{1};

  bool operator==(const NullInstruction&) const = default;
};

/// §4.1 `instruction = (direction signs, revolution signs, facing signs, shape descriptions)`,
/// plus the null instruction of §2.3 that fills the rests.
using Instruction =
    std::variant<DirectionSign, RevolutionSign, FacingSign, ShapeDescription, NullInstruction>;

}  // namespace labansim::messages
