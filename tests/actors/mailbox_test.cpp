// A mailbox keeps one queue per sender: its owner takes the next message of one partner while
// the others' wait, in their order (the monitor's step 2, docs/architecture.md); taken from
// anyone, the oldest comes first. Then the same through fibers: the owner waiting for one
// sender is not woken by another.
#include "actors/mailbox.hpp"

#include <gtest/gtest.h>

#include <boost/fiber/all.hpp>

#include "actors/runtime.hpp"

namespace labansim::actors {
namespace {

using messages::Rational;

Envelope from(messages::ActorId sender, std::uint32_t position) {
  Envelope e = envelope_of(sender, messages::kMonitor, Conversation{Rational(0), 1, 2, sender},
                           messages::Stop{});
  e.position = position;
  return e;
}

class MailboxModes : public ::testing::TestWithParam<bool> {};

TEST_P(MailboxModes, TakesOneSendersMessagesInOrderAndTheOldestFromAnyone) {
  Mailbox box(GetParam());
  // Five each from senders 3 and 1, interleaved (more than a ring holds at first).
  for (std::uint32_t k = 0; k < 5; ++k) {
    box.push(from(3, k));
    box.push(from(1, k));
  }
  Envelope in;
  for (std::uint32_t k = 0; k < 3; ++k) {
    box.pop(in, messages::ActorId{1});
    EXPECT_EQ(in.from, 1u);
    EXPECT_EQ(in.position, k);
  }
  // From anyone: 3's first four were older than 1's last two.
  for (std::uint32_t k = 0; k < 4; ++k) {
    box.pop(in, std::nullopt);
    EXPECT_EQ(in.from, 3u) << k;
    EXPECT_EQ(in.position, k);
  }
  box.pop(in, std::nullopt);
  EXPECT_EQ(in.from, 1u);
  EXPECT_EQ(in.position, 3u);
  box.pop(in, messages::ActorId{3});
  EXPECT_EQ(in.position, 4u);
  box.pop(in, messages::ActorId{1});
  EXPECT_EQ(in.position, 4u);
}

INSTANTIATE_TEST_SUITE_P(OneThreadAndSeveral, MailboxModes, ::testing::Values(false, true));

TEST(Mailbox, AnOwnerWaitingForOneSenderSleepsThroughAnothersMessages) {
  Mailbox box(false);
  std::vector<std::string> log;
  std::vector<std::function<void()>> fibers;
  fibers.push_back([&] {  // the owner
    Envelope in;
    box.pop(in, messages::ActorId{2});
    log.push_back("owner took " + std::to_string(in.from));
    box.pop(in, messages::ActorId{1});
    log.push_back("owner took " + std::to_string(in.from));
  });
  fibers.push_back([&] {
    box.push(from(1, 0));
    log.push_back("1 sent");
    boost::this_fiber::yield();  // the owner runs, and must not take 1's message first
    box.push(from(2, 0));
    log.push_back("2 sent");
  });
  run_fibers(fibers, 1);
  EXPECT_EQ(log, (std::vector<std::string>{"1 sent", "2 sent", "owner took 2", "owner took 1"}));
}

}  // namespace
}  // namespace labansim::actors
