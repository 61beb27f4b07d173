#pragma once
// Reading an LED `.lbn` score into the programs of its figures, one per staff
// (docs/frontends.md "LED scores"). Every symbol is compiled or listed in `warnings` with its
// line and the reason.
#include <string_view>

#include "frontends/read_program.hpp"
#include "messages/program.hpp"
#include "support/result.hpp"

namespace labansim::frontends {

/// LINTEL's tempo (its lintel.ini): beats per minute, 23 pixels a beat.
inline constexpr int kLintelBeatsPerMinute = 124;

Result<messages::Program> read_led(std::string_view text, std::string_view file,
                                   const ReadOptions& options, Diagnostics& warnings);

}  // namespace labansim::frontends
