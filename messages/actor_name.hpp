#pragma once
// The actors' names (docs/record.md): what the record, the trace, the logs and the command line
// call the monitor, the progression processor and each joint processor.
#include <optional>
#include <string>
#include <string_view>

#include "messages/network.hpp"

namespace labansim::messages {

/// "monitor", "progression" or the joint processor's joint ("left_wrist").
std::string actor_name(ActorId id);
/// The actor named `name` (actor_name's inverse); nullopt for any other name.
std::optional<ActorId> actor_named(std::string_view name);

}  // namespace labansim::messages
