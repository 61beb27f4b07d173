#pragma once
// The progression processor (§6): an actor like the joint processors, holding the progression
// stream, its program counters and the progression registers. It controls the movement of the
// whole body in space, the path of the centre of gravity and balance. It never touches the
// data base: everything goes through a BodyPort, which in the network is messages to the
// monitor. `handle` is its whole behaviour (one message in, one reply out), so a test can
// drive it alone with a DirectBodyPort; `run` is the fiber's loop around it.
//
//   ProgressionStart -> ProgressReport   before the first frame: the stance (§2.4)
//   BeginCycle       -> CycleReport      §2.3 step 2: its shortest delay (instruction and
//                                        generated contact times, so both fall on cycles)
//   Progress         -> ProgressReport   step 3: the support movements of the cycle
// A ProgressReport also carries the instructions dispatched to joint processors (§6; the
// monitor passes them on): swings, passed-on facings, introduced revolutions.
//   Balance          -> BalanceReport    step 5: §6.2
//
// The processor is the actor and the router: each step it calls its collaborators in a fixed
// order (progress()). Each owns its state and gets the stream as read (ProgressionContext) and
// the collaborators it needs by reference, made in the order below (docs/progression.md,
// "The processor's parts").
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "actors/body_port.hpp"
#include "actors/forbid_buffer.hpp"
#include "actors/program_counters.hpp"
#include "actors/router.hpp"
#include "messages/program.hpp"
#include "progression/context.hpp"
#include "progression/dispatch.hpp"
#include "progression/hip_twist.hpp"
#include "progression/jumps.hpp"
#include "progression/kneel.hpp"
#include "progression/kneels.hpp"
#include "progression/options.hpp"
#include "progression/pass_on.hpp"
#include "progression/path_following.hpp"
#include "progression/position_shapes.hpp"
#include "progression/registers.hpp"
#include "progression/shape_paths.hpp"
#include "progression/shape_positions.hpp"
#include "progression/side_steps.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_geometry.hpp"
#include "progression/support_levels.hpp"
#include "progression/support_sign.hpp"
#include "progression/due_cursor.hpp"
#include "progression/swing_dispatch.hpp"
#include "progression/turns.hpp"

namespace labansim::progression {

class ProgressionProcessor {
 public:
  /// The stream must outlive the processor.
  ProgressionProcessor(const messages::ProgressionStream& stream, ProgressionOptions options = {});
  /// Its collaborators hold references to each other: it is neither copied nor moved.
  ProgressionProcessor(const ProgressionProcessor&) = delete;
  ProgressionProcessor& operator=(const ProgressionProcessor&) = delete;

  messages::ActorId id() const { return messages::kProgression; }
  messages::NetworkMessage handle(const messages::NetworkMessage& in, actors::BodyPort& port);
  void run(actors::Router& router);

  const Plan& plan() const { return context_.plan; }
  const ProgressionRegisters& registers() const { return registers_; }
  bool dormant() const;
  /// Step length of a sign with no bend or stretch, once the figure is known (metres).
  double step_length() const { return context_.figure.step_length; }

 private:
  messages::ProgressReport start(const messages::ProgressionStart& s, actors::BodyPort& port);
  messages::CycleReport begin_cycle(const messages::BeginCycle& b);
  messages::ProgressReport progress(const messages::Progress& p, actors::BodyPort& port);
  messages::BalanceReport balance(const messages::Balance& b, actors::BodyPort& port);

  // The figure and its feet, measured at the first message (progression_start.cpp).
  void measure(actors::BodyPort& port);
  // The stance at the start: soft knees, and §2.4's "in the midst of the walk" for a step that
  // begins at `time` (its heel contact into `contacts`).
  void soften_knees(actors::BodyPort& port);
  void stand_in_the_midst(const Rational& time, actors::BodyPort& port,
                          std::vector<messages::GeneratedContact>& contacts);
  // The cycle's movement of the body: the first of a kneel, a flight, the active support sign,
  // a position shape, the swings the processor moves.
  void move_body(const Rational& t, const Rational& t1, actors::BodyPort& port,
                 std::vector<messages::InstructionEvent>& events,
                 std::vector<messages::GeneratedContact>& kneel_contacts);
  // The plan's swing `s` lifts: a jump takes off, a step's planned swing begins.
  void begin_swing(const Swing& s, actors::BodyPort& port);
  // §6.1 the generated contacts due to the monitor by t (issued in advance).
  std::vector<messages::GeneratedContact> due_contacts(const Rational& t);
  // §3.2 the feet's forbidden registers: freed before the processor moves, held after.
  void free_feet(actors::BodyPort& port);
  void hold_feet(actors::BodyPort& port);

  // The stream as read, the figure as measured, the processor's time (context.hpp).
  ProgressionContext context_;
  // The feet (stance.hpp) and the support level (support_levels.hpp).
  Stance stance_{context_};
  SupportLevels levels_{context_, stance_};
  // The jump in the air (jumps.hpp) and the swings in the air (steps.hpp).
  Jumps jumps_{context_, stance_};
  Steps steps_{context_, stance_, jumps_};
  // The shape paths (path_following.hpp) and the active support sign (support_sign.hpp).
  PathFollowing paths_{context_, stance_, levels_};
  SupportSign support_{context_, stance_, steps_, levels_, paths_};
  // The instructions passed on (pass_on.hpp) and the swings planned in advance
  // (swing_dispatch.hpp).
  PassOn pass_on_{context_, stance_};
  SwingDispatch dispatch_{context_, stance_, support_, paths_};
  // The whole-body turns and pivots (turns.hpp) and the twist of the hips (hip_twist.hpp).
  Turns turns_{context_, stance_, steps_, dispatch_, support_, paths_, jumps_, pass_on_};
  HipTwists hip_twists_{context_, stance_, steps_, levels_};
  // The shapes of the position kind (position_shapes.hpp) and kneeling (kneels.hpp).
  PositionShapes positions_{context_, stance_, steps_, levels_};
  Kneels kneels_{context_, stance_};

  // §6 the progression registers: what the processor dispatched, with the originals.
  ProgressionRegisters registers_;
  // §6 one set of program counters per instruction of the stream, opened at its start: the
  // live ones, by instruction (made when it opens, dropped when dormant).
  std::map<std::size_t, actors::ProgramCounters> counters_;
  DueCursor opening_;               // the counters by their instruction's start
  std::vector<std::size_t> live_;   // the counters opened and not dormant, in index order
  DueCursor issuing_;               // the plan's generated contacts by their issue time
  TimeSet boundaries_;              // the fixed times the processor needs a cycle boundary at
  // What this processor last set in each foot joint's forbidden register (handle()).
  actors::ForbiddenSent forbidden_sent_;
  // The next id of an event the processor reports.
  std::uint32_t next_id_ = (static_cast<std::uint32_t>(messages::kProgression) << 24) + 1;
};

}  // namespace labansim::progression
