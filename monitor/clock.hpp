#pragma once
// §2.3 the simulation clock as a monitor sees it: at the end of step 2 every monitor of a run
// proposes its figure's shortest delay, and the clock answers every one of them with the same
// agreement, the interval of the cycle all figures then run (network/shared_clock.hpp is the
// one of a whole run; a test can give a monitor a clock of its own).
#include <optional>

#include "messages/rational.hpp"

namespace labansim::monitor {

/// What the clock answers a monitor's proposal with.
struct ClockAgreement {
  /// True when no figure proposed anything: every processor of every figure is dormant, the
  /// run is over.
  bool over = true;
  /// The cycle's interval (> 0 unless over), exact.
  messages::Rational interval{0};
  /// The cycle ends on an output frame: step 6 records the pose at its end.
  bool frame = false;
};

class Clock {
 public:
  virtual ~Clock() = default;
  /// The figure's proposal: its shortest delay, nullopt when all its processors are dormant.
  /// Returns the agreement of the cycle, the same for every monitor of the run.
  virtual ClockAgreement agree(std::optional<messages::Rational> proposal) = 0;
};

}  // namespace labansim::monitor
