// The record file's writer and reader (actors/record_file.hpp): blocks come out in (cycle,
// figure) order whichever figure hands its cycles over first.
#include <gtest/gtest.h>

#include <sstream>
#include <utility>
#include <vector>

#include "actors/record_file.hpp"
#include "messages/codec.hpp"

namespace {

using namespace labansim;

actors::RecordedMessage message(std::uint64_t cycle, const std::string& fields) {
  actors::RecordedMessage m;
  m.conversation.cycle = cycle;
  m.conversation.step = actors::CycleStep::interrogate;
  m.from = messages::kMonitor;
  m.to = 1;
  m.type = static_cast<std::uint8_t>(messages::NetworkMessage(messages::BeginCycle{}).index());
  m.receipt_order = 1;
  m.fields = fields;
  return m;
}

actors::RecordHeader two_figures() {
  actors::RecordHeader h;
  h.labansim_version = "test";
  h.figures = {{"first", 1, std::nullopt}, {"second", 2, std::nullopt}};
  return h;
}

// The (cycle, figure) of every block of `bytes`.
std::vector<std::pair<std::uint64_t, std::size_t>> blocks_of(std::string bytes) {
  auto reader = actors::RecordReader::from_bytes(std::move(bytes), "test.lsr");
  EXPECT_TRUE(reader) << (reader ? "" : reader.error().render());
  std::vector<std::pair<std::uint64_t, std::size_t>> out;
  if (!reader) return out;
  actors::RecordBlock block;
  for (;;) {
    auto more = reader.value()->next(block);
    EXPECT_TRUE(more) << (more ? "" : more.error().render());
    if (!more || !more.value()) break;
    out.emplace_back(block.cycle, block.figure);
  }
  return out;
}

TEST(RecordWriter, TheSecondFigureHandingOverFirstWaitsForTheFirst) {
  std::string fields;
  messages::encode(messages::BeginCycle{}, fields);
  std::ostringstream out;
  {
    actors::RecordWriter writer(out, two_figures());
    const std::vector<actors::RecordedMessage> c0{message(0, fields)}, c1{message(1, fields)};
    writer.figure(1)->write(c0, 0);  // the second figure's cycle 0 before the first's
    writer.figure(1)->write(c1, 1);
    writer.figure(0)->write(c0, 0);
    writer.figure(0)->write(c1, 1);
    writer.figure(1)->finish();
    writer.figure(0)->finish();
    EXPECT_EQ(writer.messages(), 4u);
  }
  using B = std::pair<std::uint64_t, std::size_t>;
  EXPECT_EQ(blocks_of(out.str()), (std::vector<B>{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
}

TEST(RecordWriter, AFigureThatHandedNothingOverHoldsTheOthersBack) {
  std::string fields;
  messages::encode(messages::BeginCycle{}, fields);
  std::ostringstream out;
  actors::RecordWriter writer(out, two_figures());
  const std::string head = out.str();
  const std::vector<actors::RecordedMessage> c0{message(0, fields)};
  writer.figure(0)->write(c0, 0);
  EXPECT_EQ(out.str(), head) << "nothing written before the second figure handed cycle 0 over";
  writer.figure(1)->write(c0, 0);
  EXPECT_GT(out.str().size(), head.size());
}

}  // namespace
