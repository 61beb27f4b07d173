#pragma once
// §5.2: "The contact signs are compiled into contact blocks, one for each pair of objects in
// the 'contacts' sequence of the instruction", at the very beginning of the simulation, with
// the tolerances of each kind, `surround` separated into several blocks, the timing of
// `in passing` and `maintain`, and the delegates of §5.2.1 (docs/contacts.md).
#include <optional>
#include <string>
#include <vector>

#include "body/data_base.hpp"
#include "messages/contact_block.hpp"
#include "messages/program.hpp"
#include "monitor/contact_delegate.hpp"
#include "monitor/contact_room.hpp"

namespace labansim::monitor {

/// §5.2 "The distance tolerance is set from defaults associated with the kind": touch and
/// support 0; near both small positive (our values 0.02 and 0.05 m); relate from 0 to "some
/// maximum possible distance" (our value 10 m).
struct Tolerance {
  double lower = 0;
  double upper = 0;
};
Tolerance tolerance_of(messages::BlockKind kind);

/// Our choice: the slack (metres) on both limits within which a contact counts as achieved
/// (the limits of touch are both 0, which floating point meets only approximately).
inline constexpr double kAchievedSlack = 1e-3;

/// A block with what the monitor needs besides the paper's registers.
struct CompiledBlock {
  messages::ContactBlock block;
  bool maintain = false;
  bool slide = false;
  /// For the report: "anna right_hand" / "the barre".
  std::string name_1, name_2;
  /// §5.2.1 the chosen delegates' direction signs (nullopt with a delegate: generated).
  std::optional<TimedDirection> sign_1, sign_2;
  /// The figure of each place (nullopt: an object).
  std::optional<std::size_t> figure_1, figure_2;
  /// Place 2's segment surface when it is a body place (§3.1 spheres, in the segment's cross):
  /// where a sliding place 2 finds its point (docs/contacts.md, "Sliding and fixed places").
  std::vector<body::Sphere> surface_2;
};

/// A body virtual contact for a §2.2.1 surface of a figure in its standard position: the skin
/// point (bone point plus the outward normal times the radius of the segment's sphere nearest
/// it) in the segment's cross, the normal as its direction.
messages::VirtualContact body_contact(body::BodyDataBase& db, std::size_t figure,
                                      const messages::Surface& surface, bool sliding);

/// Compiles every contact sign of every figure. `bodies[f]` is figure f in its standard
/// position; `score_end` the end of the longest stream (the `until` of a maintained contact
/// that no later sign cancels). Signs naming unknown persons or objects are skipped (the
/// validator reports them). Block ids are 1, 2, ... in sign order.
std::vector<CompiledBlock> compile_contacts(const messages::Program& program,
                                            std::vector<body::BodyDataBase>& bodies,
                                            const std::vector<AuxiliaryObject>& objects,
                                            const messages::Rational& score_end);

}  // namespace labansim::monitor
