// The routing point alone: mailboxes keep their order on one thread and across threads, and
// the record holds every send and its receipt in the key's order, payloads as the codec's JSON
// (messages/codec.hpp).
#include "actors/router.hpp"

#include <gtest/gtest.h>

#include <boost/fiber/all.hpp>

#include "actors/runtime.hpp"
#include "messages/codec.hpp"

namespace labansim::actors {
namespace {

using messages::Rational;

messages::Query query(body::JointName j) {
  messages::Query q;
  q.kind = messages::Query::Kind::position;
  q.joint = j;
  return q;
}

std::string json(const messages::NetworkMessage& m) {
  std::string out;
  messages::append_json(m, out);
  return out;
}

Conversation conversation(std::uint32_t slot) {
  return Conversation{Rational(1, 3), 7, CycleStep::execute, slot};
}

// Actor 1 asks ten queries and actor 0 answers each, on `threads` threads (run_fibers: the
// fibers may migrate). `burst`: all ten are sent before actor 1 waits (more than a mailbox's
// ring holds at first; deterministic on one thread only); else one at a time, a conversation.
void exchange(Router& router, int threads, bool burst) {
  std::vector<std::function<void()>> actors;
  actors.push_back([&] {
    for (int i = 0; i < 10; ++i) {
      Letter in = router.take(messages::kMonitor);
      const auto& q = std::get<messages::Query>(in->message);
      EXPECT_EQ(q.joint, body::joint_at(i));  // first in, first out
      messages::QueryReply r;
      r.vector = body::Vec3(i, 0, 0);
      router.send(messages::kMonitor, in->from, in->conversation, r);
    }
  });
  actors.push_back([&, burst] {
    if (burst) {
      for (int i = 0; i < 10; ++i)
        router.send(1, messages::kMonitor, conversation(0), query(body::joint_at(i)));
    }
    for (int i = 0; i < 10; ++i) {
      if (!burst) router.send(1, messages::kMonitor, conversation(0), query(body::joint_at(i)));
      Letter in = router.take(1);
      EXPECT_EQ(std::get<messages::QueryReply>(in->message).vector.x, i);
    }
  });
  run_fibers(actors, threads);
}

TEST(Router, OneThreadMailboxesKeepTheirOrderAndTheRecordHasEveryReceipt) {
  Router router(2, /*record=*/true, /*concurrent=*/false);
  exchange(router, 1, /*burst=*/true);
  EXPECT_EQ(router.message_count(), 20u);
  const Record record = router.take_record();
  ASSERT_EQ(record.size(), 20u);
  EXPECT_EQ(record.receipts(), 20u);
  const auto entries = record.entries();
  // One slot: the key is the arrival order, each send followed by its receipt.
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto& e = entries[k];
    EXPECT_EQ(e.position, k);
    EXPECT_EQ(e.sequence, 2 * k + 1);
    ASSERT_TRUE(e.receipt_sequence);
    EXPECT_EQ(*e.receipt_sequence, 2 * k + 2);
    EXPECT_EQ(e.time, Rational(1, 3));
    EXPECT_EQ(e.cycle, 7u);
  }
  // The ten queries were sent first; each receiver took its messages in order.
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(entries[k].type, "Query");
    EXPECT_EQ(entries[k].to, messages::kMonitor);
    EXPECT_EQ(*entries[k].receipt_order, k + 1);
    messages::Query q;
    q.joint = body::joint_at(static_cast<int>(k));
    EXPECT_EQ(entries[k].payload, json(q));
    EXPECT_EQ(entries[10 + k].type, "QueryReply");
    EXPECT_EQ(*entries[10 + k].receipt_order, k + 1);
    messages::QueryReply r;
    r.vector = body::Vec3(static_cast<double>(k), 0, 0);
    EXPECT_EQ(entries[10 + k].payload, json(r));
  }
}

TEST(Router, ChannelMailboxesOnTwoThreadsGiveTheSameRecordAsOneThread) {
  Router one(2, true, false);
  exchange(one, 1, /*burst=*/false);
  Router two(2, true, true);
  exchange(two, 2, /*burst=*/false);
  const auto a = one.take_record().entries(), b = two.take_record().entries();
  ASSERT_EQ(a.size(), 20u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].type, k % 2 == 0 ? "Query" : "QueryReply");
    EXPECT_EQ(a[k].payload, b[k].payload);
    EXPECT_EQ(a[k].receipt_order, b[k].receipt_order);
    EXPECT_EQ(a[k].receipt_sequence, b[k].receipt_sequence);
  }
}

TEST(Router, TheRecordIsHandedOverCycleByCycleInTheKeysOrder) {
  // Sends of cycles 0, 1, 2, 3 in one slot; the sink gets cycle c once cycle c + 2 began.
  struct Sink : RecordSink {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;  // (through, messages)
    std::vector<std::uint64_t> cycles;
    void write(std::span<const RecordedMessage> m, std::uint64_t through) override {
      calls.emplace_back(through, m.size());
      for (const auto& x : m) cycles.push_back(x.conversation.cycle);
    }
  } sink;
  Router router(2, /*record=*/true, /*concurrent=*/false);
  router.set_record_sink(&sink, /*keep=*/false);
  for (std::uint64_t c = 0; c < 4; ++c) {
    for (std::uint32_t slot : {1u, 0u}) {  // arrival order is not the key's
      router.send(1, messages::kMonitor, Conversation{Rational(c), c, CycleStep::execute, slot},
                  query(body::JointName::left_wrist));
    }
  }
  ASSERT_EQ(sink.calls.size(), 2u);
  EXPECT_EQ(sink.calls[0], (std::pair<std::uint64_t, std::uint64_t>{0, 2}));
  EXPECT_EQ(sink.calls[1], (std::pair<std::uint64_t, std::uint64_t>{1, 2}));
  EXPECT_EQ(router.take_record().size(), 0u);  // nothing kept in the router
  EXPECT_EQ(sink.cycles, (std::vector<std::uint64_t>{0, 0, 1, 1, 2, 2, 3, 3}));
}

}  // namespace
}  // namespace labansim::actors
