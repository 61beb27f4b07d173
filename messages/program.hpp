#pragma once
// §2.3 / Figure 2.8: the programs of the system network for each figure of a score (one
// stream per joint processor, the progression stream, the monitor's contact program), and the
// score-level settings.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "messages/contact_sign.hpp"
#include "messages/stream.hpp"

namespace labansim::messages {

/// §2.3: "All contact signs are collected together in a single program for the monitor."
struct ContactProgram {
  std::vector<ContactSign> signs;

  bool operator==(const ContactProgram&) const = default;
};

/// The instruction stream of one joint processor.
struct JointStream {
  JointName joint = JointName::center_hip;
  Stream stream;

  bool operator==(const JointStream&) const = default;
};

/// Where a figure faces at the start (Labanotation's starting facing, a facing pin in the
/// starting position): turned `magnitude` of a whole turn in `sense` about the vertical, as
/// seen from above, from the room's forward.
struct StartingFacing {
  RevolutionSense sense = RevolutionSense::clockwise;
  Rational magnitude{0};

  bool operator==(const StartingFacing&) const = default;
};

/// The programs of one named figure (a person of the score).
struct FigureProgram {
  /// The figure's name, by which contact signs designate the person.
  std::string name;
  /// Standing height in metres, when not the body file's (exact, like all numbers of a score).
  std::optional<Rational> height;
  /// Mass in kilograms, when not the body file's.
  std::optional<Rational> mass;
  /// Path of a body file (docs/body.md), relative to the score; nullopt: the standard body.
  std::optional<std::string> body_file;
  /// §3: the root of the body tree (any body joint); nullopt: center hip.
  std::optional<JointName> root;
  /// The facing the figure starts with; nullopt: the room's forward.
  std::optional<StartingFacing> facing;
  /// One stream per joint processor, in written order (the validator rejects duplicates).
  std::vector<JointStream> streams;
  /// §6: support instructions.
  ProgressionStream progression;
  /// §2.3: the monitor's contact signs.
  ContactProgram contacts;

  bool operator==(const FigureProgram&) const = default;
};

/// How a coordinate triple maps to a direction (docs/language.md): `cube` places the 26
/// non-place triples on the cube of Figure 2.2; `sphere` puts every level at 45° as Labanotation
/// practice (and LabanotationSuite) does.
enum class CoordinateConvention : std::uint8_t { cube, sphere };

/// Settings that hold for the whole score.
struct ScoreSettings {
  /// §2.3: the real time of one simulation time unit, in seconds; nullopt: 1.
  std::optional<Rational> seconds_per_time_unit;
  /// Default frames per second of the output (the command line may override); nullopt: 25.
  std::optional<Rational> frame_rate;
  /// nullopt: cube.
  std::optional<CoordinateConvention> convention;

  bool operator==(const ScoreSettings&) const = default;
};

/// A box standing in the room (§2.2.4 auxiliary object): centre and edge lengths along the
/// room's X, Y and Z, metres.
struct BoxObject {
  Vector centre;
  Vector size;
  bool operator==(const BoxObject&) const = default;
};
/// A bar (a barre, a rail): the segment between two room points, with a radius, metres.
struct BarObject {
  Vector from;
  Vector to;
  double radius = 0;
  bool operator==(const BarObject&) const = default;
};
/// A score-level `object "name" ...`: an auxiliary object that contact signs name.
struct ObjectDeclaration {
  std::string name;
  std::variant<BoxObject, BarObject> shape;
  bool operator==(const ObjectDeclaration&) const = default;
};
/// The floor (the z = 0 plane) always exists; contact signs call it "floor" or "the floor".
inline bool is_floor_name(std::string_view name) { return name == "floor" || name == "the floor"; }

/// A whole score: settings, the auxiliary objects and the programs of every figure in it.
struct Program {
  ScoreSettings settings;
  std::vector<ObjectDeclaration> objects;
  std::vector<FigureProgram> figures;

  bool operator==(const Program&) const = default;
};

/// The time at which the last stream, progression instruction or contact sign of the score
/// ends: the simulation's expected end (a run stops when every processor is dormant, which is
/// then). 0 for a score with nothing in it.
Rational score_end(const Program& program);

/// Gives back the spare capacity of the program's streams (their vectors grew as they were
/// read): a long score's program is held for the whole run (issue 23). Pointers into the
/// program are invalidated.
void compact(Program& program);

}  // namespace labansim::messages
