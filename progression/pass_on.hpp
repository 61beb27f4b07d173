#pragma once
// §6.1 the instructions the progression processor passes on to the support joints'
// processors: "Facing signs for a support joint are passed on to their respective processor
// input streams", and the revolution signs a whole-body revolution introduces (dispatch.hpp,
// ProgressionContext::passed_on); and what it reads back of the feet those processors turn
// (docs/progression.md, "Dispatching").
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/registers.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

/// Which instructions to pass on are sent. Writes the feet's frames (adopt_turns).
class PassOn {
 public:
  PassOn(const ProgressionContext& context, Stance& stance);

  /// §6.1 passed on in advance, by the cycle before the one they start in: every instruction
  /// not sent yet that starts by t1 goes to `out`, and into `interpreted` with its original.
  void due(const Rational& t1, std::vector<messages::Dispatch>& out,
           std::vector<InterpretedInstruction>& interpreted);
  /// Whether the processor of `ankle` turns its foot at t (a facing or revolution passed on to
  /// it is running: start <= t < end); the progression processor then leaves the foot free.
  bool turns_foot(body::JointName ankle, const Rational& t) const;
  /// A planted foot that its processor turned in the last cycle (start < t <= end) keeps the
  /// turn about the vertical (chosen: its yaw, read from the foot's frame through the port;
  /// the foot stays flat on its spot).
  void adopt_turns(const Rational& t, actors::BodyPort& port);

 private:
  const ProgressionContext& context_;
  Stance& stance_;
  std::vector<bool> passed_;  // parallel to context_.passed_on
};

}  // namespace labansim::progression
