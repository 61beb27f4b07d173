#pragma once
// §5.2 the contact block and the virtual contact: what the monitor compiles a contact sign into
// and what it attaches to a delegate's direction instruction (its §4.1.1 "contacts" register).
// Plain data; the monitor owns the blocks (monitor/contact_processor.hpp), the processors hold
// copies of the registers they need.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "body/geometry.hpp"
#include "body/skeleton.hpp"
#include "messages/rational.hpp"

namespace labansim::messages {

/// §5.2 virtual contact source `body`: a segment of a figure (by the figure's index in the
/// score), optionally one of its surface spheres.
struct ContactBodySource {
  std::size_t figure = 0;
  body::SegmentName which = body::SegmentName::room;
  std::optional<std::size_t> using_sphere;
  bool operator==(const ContactBodySource&) const = default;
};
/// §5.2 virtual contact source `other`: an auxiliary object of the room
/// (monitor/contact_room.hpp), by index; 0 is the floor.
struct ContactObjectSource {
  std::size_t object = 0;
  bool operator==(const ContactObjectSource&) const = default;
};

/// §5.2 `virtual contact = (source: (body: (which: segment; using: (sphere, nil)), other:
/// object); location: (fixed, sliding); direction: (vector, nil); point: vector)`.
struct VirtualContact {
  using BodySource = ContactBodySource;
  using ObjectSource = ContactObjectSource;
  enum class Location : std::uint8_t { fixed, sliding };

  std::variant<BodySource, ObjectSource> source;
  Location location = Location::fixed;
  /// The contact direction in the local cross of the segment (or the room for an object).
  std::optional<body::Vec3> direction;
  /// Body: the surface point in the segment's cross (origin at its anatomical proximal joint).
  /// Object: the room point found during achievement (the closest point of the object).
  body::Vec3 point{0.0};

  bool operator==(const VirtualContact&) const = default;
};

/// The kind of relation a block came from (§2.2.4), kept for the report and the tolerances.
enum class BlockKind : std::uint8_t { relate, near, touch, support };

/// §5.2 `contact block`, register by register.
struct ContactBlock {
  /// Our identifier (unique within one figure's monitor), for messages and the report.
  std::uint32_t id = 0;
  BlockKind kind = BlockKind::touch;
  /// The contact sign this block came from (several blocks share one: surround, many objects).
  std::uint32_t sign = 0;

  // timing
  Rational at{0};
  Rational duration_remaining{0};
  /// nullopt: nil, "movements of the joints will break the contact naturally".
  std::optional<Rational> until;

  // relationship
  double upper_limit = 0;
  double lower_limit = 0;
  double initial_distance = 0;
  double current_distance = 0;
  body::Vec3 difference_vector{0.0};
  /// Support contacts only: the weight borne (nil otherwise).
  std::optional<double> weight;

  // contact 1 (always active)
  VirtualContact place_1;
  std::optional<body::JointName> delegate_1;
  double influence_1 = 0;
  Rational duration_interval_1{0};

  // contact 2
  VirtualContact place_2;
  std::optional<body::JointName> delegate_2;
  double influence_2 = 0;
  Rational duration_interval_2{0};
  enum class Role : std::uint8_t { active, passive } role = Role::passive;

  bool operator==(const ContactBlock&) const = default;
};

}  // namespace labansim::messages
