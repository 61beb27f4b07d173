#pragma once
// The level of a support sign (support_levels.cpp): low bends the legs, high lifts the heels.
#include "messages/instructions.hpp"

namespace labansim::progression {

/// The level of a support sign's triple (a modified triple without head: middle).
messages::Level support_level(const messages::DirectionSign& d);

}  // namespace labansim::progression
