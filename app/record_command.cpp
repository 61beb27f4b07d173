// `labansim record print RUN.lsr [--actor NAME] [--cycle A..B] [--type T]`: a record file as
// JSON Lines (docs/record.md): the header, then one line per message in the record's order.
// The whole record is read and checked before the first line is printed.
#include <cstdio>
#include <iostream>
#include <memory>

#include "actors/record_file.hpp"
#include "actors/step_name.hpp"
#include "app/commands.hpp"
#include "app/record_output.hpp"
#include "messages/actor_name.hpp"
#include "messages/codec.hpp"
#include "messages/codec_archives.hpp"

namespace labansim::app {
namespace {

struct PrintOptions {
  std::string record;
  std::string actor;
  std::string cycles;
  std::string type;
};

int fail(const std::string& file, const std::string& message, const std::string& expected,
         const std::string& found) {
  Diagnostics d;
  d.add(Diagnostic{file, {}, message, expected, found, ""});
  std::cerr << d.render();
  return 1;
}

// "A..B" (either end may be left out) as [first, last].
std::optional<std::pair<std::uint64_t, std::uint64_t>> cycle_range(const std::string& text) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) return std::nullopt;
  try {
    const std::string a = text.substr(0, dots), b = text.substr(dots + 2);
    std::size_t used = 0;
    const std::uint64_t first = a.empty() ? 0 : std::stoull(a, &used);
    if (!a.empty() && used != a.size()) return std::nullopt;
    const std::uint64_t last = b.empty() ? ~std::uint64_t{0} : std::stoull(b, &used);
    if (!b.empty() && used != b.size()) return std::nullopt;
    if (first > last) return std::nullopt;
    return std::pair{first, last};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The record's messages as JSON Lines, each send with its receipt's sequence.
void print_line(std::ostream& out, const actors::RecordHeader& h, const actors::RecordBlock& b,
                const actors::RecordedMessage& m, std::uint64_t sequence,
                const messages::NetworkMessage& message) {
  std::string line = "{\"sequence\":" + std::to_string(sequence) + ",\"figure\":";
  messages::codec::JsonWriter w(line);
  w.string(h.figures[b.figure].name);
  line += ",\"cycle\":" + std::to_string(b.cycle) + ",\"time\":\"" +
          messages::to_string(m.conversation.time) + "\",\"step\":\"" +
          std::string(actors::step_name(m.conversation.step)) +
          "\",\"slot\":" + std::to_string(m.conversation.slot) +
          ",\"position\":" + std::to_string(m.position) + ",\"from\":\"" + messages::actor_name(m.from) +
          "\",\"to\":\"" + messages::actor_name(m.to) + "\",\"type\":\"" +
          std::string(messages::type_name(message)) + "\",\"receipt_order\":" +
          (m.receipt_order ? std::to_string(m.receipt_order) : std::string("null")) +
          ",\"fields\":";
  messages::append_json(message, line);
  line += "}\n";
  out << line;
}

int print(const PrintOptions& o) {
  std::optional<messages::ActorId> actor;
  if (!o.actor.empty()) {
    actor = messages::actor_named(o.actor);
    if (!actor)
      return fail(o.record, "unknown actor", "monitor, progression or a joint's name", o.actor);
  }
  std::uint8_t type = messages::kMessageTypes;
  if (!o.type.empty()) {
    type = messages::type_index(o.type);
    if (type == messages::kMessageTypes)
      return fail(o.record, "unknown message type", "a type of messages/network.hpp", o.type);
  }
  std::optional<std::pair<std::uint64_t, std::uint64_t>> range;
  if (!o.cycles.empty()) {
    range = cycle_range(o.cycles);
    if (!range) return fail(o.record, "bad cycle range", "A..B with A <= B", o.cycles);
  }
  // First pass: every block and every message's fields decode; the run's last cycle.
  auto opened = actors::RecordReader::open(o.record);
  if (!opened) return std::cerr << opened.error().render(), 1;
  actors::RecordBlock block;
  std::uint64_t last = 0;
  for (;;) {
    auto more = opened.value()->next(block);
    if (!more) return std::cerr << more.error().render(), 1;
    if (!more.value()) break;
    last = block.cycle;
    for (const auto& m : block.messages) {
      auto d = messages::decode(m.fields, m.type, nullptr, o.record,
                                opened.value()->offset_of(m.fields));
      if (!d) return std::cerr << d.error().render(), 1;
    }
  }
  if (range && range->first > last)
    return fail(o.record, "cycle range outside the run", "cycles within 0.." + std::to_string(last),
                o.cycles);
  auto reader = std::move(actors::RecordReader::open(o.record).value());
  const actors::RecordHeader& h = reader->header();
  std::cout << "{\"header\":" << actors::header_json(h) << "}\n";
  std::uint64_t sequence = 0;
  while (reader->next(block).value()) {
    for (const auto& m : block.messages) {
      const std::uint64_t seq = ++sequence;
      if (m.receipt_order) ++sequence;
      if (actor && m.from != *actor && m.to != *actor) continue;
      if (type != messages::kMessageTypes && m.type != type) continue;
      if (range && (block.cycle < range->first || block.cycle > range->second)) continue;
      print_line(std::cout, h, block, m, seq, messages::decode(m.fields, m.type, nullptr).value());
    }
  }
  std::cout.flush();
  return 0;
}

int hash(const std::string& path) {
  auto opened = actors::RecordReader::open(path);
  if (!opened) return std::cerr << opened.error().render(), 1;
  actors::RecordBlock block;
  for (;;) {
    auto more = opened.value()->next(block);
    if (!more) return std::cerr << more.error().render(), 1;
    if (!more.value()) break;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx",
                static_cast<unsigned long long>(opened.value()->hash()));
  std::cout << text << "\n";
  return 0;
}

}  // namespace

void register_record_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("record", "Read a run's message record (docs/record.md)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<PrintOptions>();
  CLI::App* p = cmd->add_subcommand("print", "Print a record as JSON Lines");
  p->add_option("record", o->record, "The record file (run --record)")->required();
  p->add_option("--actor", o->actor, "Only messages from or to this actor");
  p->add_option("--cycle", o->cycles, "Only cycles A..B (either end may be left out)");
  p->add_option("--type", o->type, "Only messages of this type (BeginCycle, Query, ...)");
  p->callback([o, &exit_code] { exit_code = print(*o); });
  CLI::App* h =
      cmd->add_subcommand("hash", "Print the hash of a record's messages (golden records)");
  h->add_option("record", o->record, "The record file")->required();
  h->callback([o, &exit_code] { exit_code = hash(o->record); });
}

}  // namespace labansim::app
