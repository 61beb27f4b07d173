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

EnvelopePool pool(false);

Letter from(messages::ActorId sender, std::uint32_t position) {
  Envelope e = envelope_of(sender, messages::kMonitor, Conversation{Rational(0), 1, CycleStep::interrogate, sender},
                           messages::Stop{});
  e.position = position;
  return pool.letter_of(std::move(e));
}

class MailboxModes : public ::testing::TestWithParam<bool> {};

TEST_P(MailboxModes, TakesOneSendersMessagesInOrderAndTheOldestFromAnyone) {
  Mailbox box(GetParam());
  // Five each from senders 3 and 1, interleaved (more than a ring holds at first).
  for (std::uint32_t k = 0; k < 5; ++k) {
    box.push(from(3, k));
    box.push(from(1, k));
  }
  Letter in;
  for (std::uint32_t k = 0; k < 3; ++k) {
    in = box.pop(messages::ActorId{1});
    EXPECT_EQ(in->from, 1u);
    EXPECT_EQ(in->position, k);
  }
  // From anyone: 3's first four were older than 1's last two.
  for (std::uint32_t k = 0; k < 4; ++k) {
    in = box.pop(std::nullopt);
    EXPECT_EQ(in->from, 3u) << k;
    EXPECT_EQ(in->position, k);
  }
  in = box.pop(std::nullopt);
  EXPECT_EQ(in->from, 1u);
  EXPECT_EQ(in->position, 3u);
  in = box.pop(messages::ActorId{3});
  EXPECT_EQ(in->position, 4u);
  in = box.pop(messages::ActorId{1});
  EXPECT_EQ(in->position, 4u);
}

// A letter's envelope goes back to its pool when the letter is dropped and is the next one
// lent, holding its last message until it is filled again; `fill` assigns a message of the
// type the envelope holds and replaces one of another type.
TEST(EnvelopePool, LendsAGivenBackEnvelopeAgainAndFillReplacesItsMessage) {
  EnvelopePool lender(false);
  Envelope* first = nullptr;
  {
    Letter a = lender.letter();
    first = a.get();
    fill(a->message, messages::BeginCycle{Rational(1, 3), Rational(1, 6)});
    Letter b = lender.letter();
    EXPECT_NE(b.get(), first);
  }
  // b was given back first, then a (locals die in reverse order): a is lent first.
  Letter other = lender.letter();
  EXPECT_EQ(other.get(), first);
  Letter next = lender.letter();
  EXPECT_NE(next.get(), first);
  ASSERT_TRUE(std::holds_alternative<messages::BeginCycle>(other->message));
  EXPECT_EQ(std::get<messages::BeginCycle>(other->message).time, Rational(1, 3));
  fill(other->message, messages::BeginCycle{Rational(2), Rational(1)});
  EXPECT_EQ(std::get<messages::BeginCycle>(other->message).elapsed, Rational(1));
  messages::CycleReport report;
  report.active.resize(3);
  fill(other->message, std::move(report));
  ASSERT_TRUE(std::holds_alternative<messages::CycleReport>(other->message));
  EXPECT_EQ(std::get<messages::CycleReport>(other->message).active.size(), 3u);
  fill(other->message, messages::NetworkMessage(messages::Stop{}));
  EXPECT_TRUE(std::holds_alternative<messages::Stop>(other->message));
}

INSTANTIATE_TEST_SUITE_P(OneThreadAndSeveral, MailboxModes, ::testing::Values(false, true));

TEST(Mailbox, AnOwnerWaitingForOneSenderSleepsThroughAnothersMessages) {
  Mailbox box(false);
  std::vector<std::string> log;
  std::vector<std::function<void()>> fibers;
  fibers.push_back([&] {  // the owner
    Letter in = box.pop(messages::ActorId{2});
    log.push_back("owner took " + std::to_string(in->from));
    in = box.pop(messages::ActorId{1});
    log.push_back("owner took " + std::to_string(in->from));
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
