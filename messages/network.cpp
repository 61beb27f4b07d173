#include "messages/network.hpp"


namespace labansim::messages {

std::string_view type_name(const NetworkMessage& m) {
  static constexpr std::string_view names[] = {
      "BeginCycle",   "CycleReport",     "Execute",         "ExecuteDone",
      "Query",        "QueryReply",      "Mutation",        "MutationReply",
      "Stop",         "AttachContact",   "ContactAck",      "ContactQuery",
      "ContactPoint", "ContactProgress", "AchieveContacts", "ProgressionStart",
      "Progress",     "ProgressReport",  "Balance",         "BalanceReport",
      "Dispatch",     "DispatchAck"};
  return names[m.index()];
}

}  // namespace labansim::messages
