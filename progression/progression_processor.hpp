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
#include "progression/options.hpp"
#include "progression/pass_on.hpp"
#include "progression/path_following.hpp"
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
  // §6.1 whole-body shapes of the position kind: the supports' places (shape_positions.cpp).
  // Each cycle inside one: true when it moved the body (then nothing else does).
  bool assume_position(const Rational& t, const Rational& t1, actors::BodyPort& port,
                       std::vector<messages::InstructionEvent>& events);
  void begin_position(PositionShape& ps, actors::BodyPort& port);
  // Each position shape begun by t: what cannot be assumed is reported (once, at its start).
  void check_positions(const Rational& t, std::vector<messages::InstructionEvent>& events);
  void position_times(std::vector<Rational>& times) const;     // its phases fall on cycles
  std::map<std::size_t, PositionShape> positions_;             // by index into whole_body_
  std::vector<messages::GeneratedContact> position_contacts_;  // due to the monitor
  // Kneeling: a knee's sign brings it to the floor, its ankle's next sign rises (kneel.cpp).
  struct KneelState {
    KneelSign sign;
    bool begun = false, rising = false, done = false;
    std::optional<body::JointName> other;  // the other ankle while its foot supports
    Vec3 fwd{1, 0, 0}, centre0{0.0}, a0{0.0}, a1{0.0}, hip_rest{0.0}, centre_from_other{0.0};
    Mat3 f0{1.0}, f1{1.0};
    bool both = false;  // with the other knee at once: pivoting on the toes
    Vec3 left{0, 1, 0}, knee0{0.0}, toe{0.0}, thigh_dir0{0, 0, 1}, hip_from_centre{0.0};
    Mat3 thigh_turn{1.0};
    // Where the rise sets the foot down: its spot, or below it, flat, when it was lifted.
    bool lifted = false;
    Vec3 a_end{0.0};
    Mat3 f_end{1.0};
    Vec3 shift{0.0};  // the hips' sideways shift at the bottom (one knee)
    double psi = 0, thigh = 0, shank = 0, lambda0 = 0, lambda1 = 0, beta0 = 0, beta1 = 0;
  };
  std::vector<KneelState> kneels_;
  bool kneel(const Rational& t, const Rational& t1, actors::BodyPort& port,
             std::vector<messages::GeneratedContact>& contacts);
  bool kneel_governs(const Rational& t) const;
  void begin_kneel(KneelState& k, actors::BodyPort& port);
  Vec3 kneel_hip(const KneelState& k, double s) const;
  void kneel_pose(const KneelState& k, double s, bool rising, actors::BodyPort& port);
  std::uint32_t next_id_ = (static_cast<std::uint32_t>(messages::kProgression) << 24) + 1;
};

}  // namespace labansim::progression
