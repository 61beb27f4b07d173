#pragma once
// CAF-style expectations on a SteppingNetwork (network/stepping.hpp):
//   expect<messages::BeginCycle>(net).from(kMonitor).to(left_hip);
// checks that the oldest held message is a BeginCycle from the monitor to the left hip's
// processor, delivers it and runs the network until it waits again; a mismatch fails the test
// with what was held instead.
#include <gtest/gtest.h>

#include <string>

#include "body/skeleton.hpp"
#include "messages/actor_name.hpp"
#include "messages/network.hpp"
#include "network/stepping.hpp"

namespace labansim::network::testing {

using messages::actor_name;

/// "Type from -> to (step s, slot n)" of a held message.
inline std::string describe(const actors::Envelope& e) {
  return std::string(messages::type_name(e.message)) + " " + actor_name(e.from) + " -> " +
         actor_name(e.to) + " (step " + std::to_string(static_cast<int>(e.conversation.step)) +
         ", slot " + std::to_string(e.conversation.slot) + ")";
}

template <typename T>
class Expect {
 public:
  explicit Expect(SteppingNetwork& net) : net_(net) {}
  Expect& from(messages::ActorId a) {
    from_ = a;
    return *this;
  }
  /// The step of the cycle its conversation must belong to.
  Expect& in(actors::CycleStep step) {
    step_ = step;
    return *this;
  }
  /// Checks the held message against the expectation, delivers it and returns its payload
  /// (a default T when it did not match).
  T to(messages::ActorId b) {
    const actors::Envelope* e = net_.next();
    if (e == nullptr) {
      ADD_FAILURE() << "expected " << messages::type_name(messages::NetworkMessage(T{})) << " to "
                    << actor_name(b) << ", nothing is held";
      return T{};
    }
    const T* m = std::get_if<T>(&e->message);
    const bool ok = m != nullptr && (!from_ || e->from == *from_) && e->to == b &&
                    (!step_ || e->conversation.step == *step_);
    if (!ok) {
      ADD_FAILURE() << "expected " << messages::type_name(messages::NetworkMessage(T{}))
                    << (from_ ? " from " + actor_name(*from_) : std::string()) << " to "
                    << actor_name(b)
                    << (step_ ? " in step " + std::to_string(static_cast<int>(*step_))
                              : std::string())
                    << ", held: " << describe(*e);
      return T{};
    }
    T copy = *m;
    net_.deliver();
    return copy;
  }

 private:
  SteppingNetwork& net_;
  std::optional<messages::ActorId> from_;
  std::optional<actors::CycleStep> step_;
};

template <typename T>
Expect<T> expect(SteppingNetwork& net) {
  return Expect<T>(net);
}

/// Delivers held messages while each is one of `Ts` (the queries and mutations of a
/// conversation, say); returns how many.
template <typename... Ts>
std::size_t allow(SteppingNetwork& net) {
  std::size_t n = 0;
  while (const actors::Envelope* e = net.next()) {
    if (!(std::holds_alternative<Ts>(e->message) || ...)) break;
    net.deliver();
    ++n;
  }
  return n;
}

}  // namespace labansim::network::testing
