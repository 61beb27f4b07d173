#include "messages/actor_name.hpp"

namespace labansim::messages {

std::string actor_name(ActorId id) {
  if (id == kMonitor) return "monitor";
  if (id == kProgression) return "progression";
  return std::string(body::name(body::joint_at(id - 1)));
}

std::optional<ActorId> actor_named(std::string_view name) {
  if (name == "monitor") return kMonitor;
  if (name == "progression") return kProgression;
  const auto j = body::joint_from_name(name);
  if (!j || body::index(*j) >= body::kBodyJointCount) return std::nullopt;
  return processor_actor(*j);
}

}  // namespace labansim::messages
