#pragma once
// The cycle steps' names (docs/record.md): what the record, the logs and a divergence call them.
#include <string_view>

#include "actors/mailbox.hpp"

namespace labansim::actors {

/// "start", "contacts", "interrogate", "progression", "execute", "balance" or "stop".
constexpr std::string_view step_name(CycleStep s) {
  constexpr std::string_view names[] = {"start",   "contacts", "interrogate", "progression",
                                        "execute", "balance",  "stop"};
  return names[static_cast<int>(s)];
}

}  // namespace labansim::actors
