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
// monitor passes them on): swings, passed-on facings, introduced revolutions (swing_dispatch).
//   Balance          -> BalanceReport    step 5: §6.2
#include <map>
#include <memory>
#include <optional>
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
#include "progression/swing_dispatch.hpp"
#include "progression/turns.hpp"

namespace labansim::progression {

class ProgressionProcessor {
 public:
  /// The stream must outlive the processor.
  ProgressionProcessor(const messages::ProgressionStream& stream, ProgressionOptions options = {});

  messages::ActorId id() const { return messages::kProgression; }
  messages::NetworkMessage handle(const messages::NetworkMessage& in, actors::BodyPort& port);
  void run(actors::Router& router);

  const Plan& plan() const { return context_.plan; }
  const ProgressionRegisters& registers() const { return registers_; }
  bool dormant() const;
  /// Step length of a sign with no bend or stretch, once the figure is known (metres).
  double step_length() const { return context_.figure.step_length; }

 private:
  // The stream as read, and the figure as measured (context.hpp).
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
  // The shapes of the position kind (position_shapes.hpp).
  PositionShapes positions_{context_, stance_, steps_, levels_};
  // Kneeling (kneels.hpp).
  Kneels kneels_{context_, stance_};
  // What this processor last set in each foot joint's forbidden register (handle()).
  actors::ForbiddenSent forbidden_sent_;

  messages::ProgressReport start(const messages::ProgressionStart& s, actors::BodyPort& port);
  messages::CycleReport begin_cycle(const messages::BeginCycle& b);
  messages::ProgressReport progress(const messages::Progress& p, actors::BodyPort& port);
  messages::BalanceReport balance(const messages::Balance& b, actors::BodyPort& port);

  void measure(actors::BodyPort& port);
  void begin_swing(const Swing& s, actors::BodyPort& port);
  std::vector<messages::GeneratedContact> due_contacts(const Rational& t);
  void free_feet(actors::BodyPort& port);
  void hold_feet(actors::BodyPort& port);
  ProgressionRegisters registers_;
  std::vector<std::unique_ptr<actors::ProgramCounters>> counters_;
  std::vector<messages::Stream> actions_;
  std::vector<Rational> starts_;
  std::vector<bool> opened_;
  std::vector<bool> issued_;  // generated contacts already issued
  std::uint32_t next_id_ = (static_cast<std::uint32_t>(messages::kProgression) << 24) + 1;
};

}  // namespace labansim::progression
