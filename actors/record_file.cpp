#include "actors/record_file.hpp"

#include <xxhash.h>

#include <fstream>
#include <sstream>

#include "messages/codec.hpp"
#include "messages/codec_archives.hpp"

namespace labansim::messages::codec {

template <class A>
void describe(A& a, actors::RecordFigure& m) {
  a("name", m.name);
  a("body_hash", m.body_hash);
  a("body_file", m.body_file);
}
template <class A>
void describe(A& a, actors::RecordHeader& m) {
  a("labansim_version", m.labansim_version);
  a("score_path", m.score_path);
  a("score_text", m.score_text);
  a("score_hash", m.score_hash);
  a("rate_thousandths", m.rate_thousandths);
  a("bpm_thousandths", m.bpm_thousandths);
  a("policy", m.policy);
  a("seed", m.seed);
  a("easing", m.easing);
  a("shape_paths", m.shape_paths);
  a("threads", m.threads);
  a("frame_rate", m.frame_rate);
  a("seconds_per_unit", m.seconds_per_unit);
  a("figures", m.figures);
}

}  // namespace labansim::messages::codec

namespace labansim::actors {

std::uint64_t text_hash(std::string_view text) { return XXH3_64bits(text.data(), text.size()); }

std::uint64_t body_hash(const body::BodyDataBase& standard) {
  std::string bytes;
  messages::codec::BinaryWriter w(bytes);
  w.put(standard.height());
  w.put(standard.total_mass());
  for (int i = 0; i < body::kBodySegmentCount; ++i) {
    const body::Segment& s = standard.segment(body::segment_at(i));
    w.put(s.distance);
    w.put(s.mass);
    w.put(s.centroid);
    w.put(s.twist.positive_limit);
    w.put(s.twist.negative_limit);
    for (const auto& sphere : s.surface) w.put(sphere.radius);
  }
  w.put(messages::codec::state_of(standard));
  return text_hash(bytes);
}

std::string header_json(const RecordHeader& h) {
  std::string out;
  messages::codec::JsonWriter(out).object(h);
  return out;
}

// --- writing -------------------------------------------------------------------------------

class RecordWriter::FigureSink final : public RecordSink {
 public:
  FigureSink(RecordWriter& w, std::size_t f) : w_(w), f_(f) {}
  void write(std::span<const RecordedMessage> messages, std::uint64_t through) override {
    w_.add(f_, messages, through);
  }
  void finish() override { w_.finish(f_); }

 private:
  RecordWriter& w_;
  std::size_t f_;
};

RecordWriter::RecordWriter(std::ostream& out, const RecordHeader& header)
    : out_(out),
      queued_(header.figures.size()),
      through_(header.figures.size(), 0),
      finished_(header.figures.size(), false) {
  for (std::size_t f = 0; f < header.figures.size(); ++f)
    sinks_.push_back(std::make_unique<FigureSink>(*this, f));
  std::string h;
  messages::codec::BinaryWriter w(h);
  w.put(header);
  std::string start(kRecordMagic, sizeof kRecordMagic);
  for (int i = 0; i < 4; ++i) start.push_back(static_cast<char>(kRecordVersion >> (8 * i)));
  messages::codec::BinaryWriter(start).varint(h.size());
  out_.write(start.data(), static_cast<std::streamsize>(start.size()));
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
}

RecordWriter::~RecordWriter() = default;

RecordSink* RecordWriter::figure(std::size_t f) { return sinks_.at(f).get(); }

void RecordWriter::add(std::size_t figure, std::span<const RecordedMessage> messages,
                       std::uint64_t through) {
  std::lock_guard lock(mutex_);
  auto& queue = queued_[figure];
  for (std::size_t i = 0; i < messages.size();) {
    // One block per cycle and time (a cycle has one time).
    const RecordedMessage& first = messages[i];
    std::size_t n = 0;
    while (i + n < messages.size() &&
           messages[i + n].conversation.cycle == first.conversation.cycle &&
           messages[i + n].conversation.time == first.conversation.time)
      ++n;
    Block b{first.conversation.cycle, {}};
    std::size_t size = 32;  // the head, then at most 24 bytes a message besides its fields
    for (std::size_t k = i; k < i + n; ++k) size += 24 + messages[k].fields.size();
    b.bytes.reserve(size);
    messages::codec::BinaryWriter w(b.bytes);
    w.put(figure);
    w.put(first.conversation.cycle);
    w.put(first.conversation.time);
    w.put(n);
    for (std::size_t k = i; k < i + n; ++k) {
      const RecordedMessage& m = messages[k];
      w.put(static_cast<std::uint8_t>(m.conversation.step));
      w.put(m.conversation.slot);
      w.put(m.position);
      w.put(m.from);
      w.put(m.to);
      w.put(m.type);
      w.put(m.receipt_order);
      w.varint(m.fields.size());
      b.bytes.append(m.fields);
    }
    messages_ += n;
    queue.push_back(std::move(b));
    i += n;
  }
  // Cycles handed over: through + 1 (0 before the first hand-over), saturating at the end.
  const std::uint64_t handed = through == ~std::uint64_t{0} ? through : through + 1;
  through_[figure] = std::max(through_[figure], handed);
  drain();
}

void RecordWriter::finish(std::size_t figure) {
  std::lock_guard lock(mutex_);
  finished_[figure] = true;
  through_[figure] = ~std::uint64_t{0};
  drain();
  for (bool f : finished_) {
    if (!f) return;
  }
  std::string trailer(1, '\0');
  messages::codec::BinaryWriter w(trailer);
  w.varint(messages_);
  w.varint(blocks_);
  out_.write(trailer.data(), static_cast<std::streamsize>(trailer.size()));
  out_.flush();
}

// Writes the queued blocks of the cycles every figure has handed over, in (cycle, figure) order.
void RecordWriter::drain() {
  const std::uint64_t handed = *std::min_element(through_.begin(), through_.end());
  std::vector<std::size_t> next(queued_.size(), 0);
  for (;;) {
    std::size_t best = queued_.size();
    for (std::size_t f = 0; f < queued_.size(); ++f) {
      if (next[f] == queued_[f].size() || queued_[f][next[f]].cycle >= handed) continue;
      if (best == queued_.size() || queued_[f][next[f]].cycle < queued_[best][next[best]].cycle)
        best = f;
    }
    if (best == queued_.size()) break;
    const std::string& bytes = queued_[best][next[best]++].bytes;
    scratch_.assign(1, '\1');
    messages::codec::BinaryWriter(scratch_).varint(bytes.size());
    out_.write(scratch_.data(), static_cast<std::streamsize>(scratch_.size()));
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    ++blocks_;
  }
  for (std::size_t f = 0; f < queued_.size(); ++f)
    queued_[f].erase(queued_[f].begin(), queued_[f].begin() + static_cast<std::ptrdiff_t>(next[f]));
}

// --- reading -------------------------------------------------------------------------------

Diagnostics RecordReader::error(std::size_t at, std::string message, std::string expected,
                                std::string found) const {
  Diagnostics d;
  d.add(Diagnostic{name_,
                   {},
                   std::move(message),
                   std::move(expected),
                   std::move(found),
                   "byte " + std::to_string(at)});
  return d;
}

Result<std::unique_ptr<RecordReader>> RecordReader::open(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Diagnostics d;
    d.add(Diagnostic{path, {}, "cannot read the record", "a readable file", "", ""});
    return failure(std::move(d));
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return from_bytes(std::move(ss).str(), path);
}

Result<std::unique_ptr<RecordReader>> RecordReader::from_bytes(std::string bytes,
                                                               std::string name) {
  std::unique_ptr<RecordReader> r(new RecordReader());
  r->name_ = std::move(name);
  r->bytes_ = std::move(bytes);
  auto h = r->read_header();
  if (!h) return failure(h.error());
  return r;
}

Result<bool> RecordReader::read_header() {
  if (bytes_.size() < sizeof kRecordMagic ||
      bytes_.compare(0, sizeof kRecordMagic, kRecordMagic, sizeof kRecordMagic) != 0)
    return failure(error(0, "not a labansim record", "the magic \"LABANREC\"",
                         "\"" + bytes_.substr(0, std::min<std::size_t>(8, bytes_.size())) + "\""));
  if (bytes_.size() < 12)
    return failure(error(8, "truncated record", "a format version", "the end"));
  std::uint32_t version = 0;
  for (int i = 0; i < 4; ++i)
    version |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes_[8 + i])) << (8 * i);
  if (version != kRecordVersion)
    return failure(error(8, "a record of another format version",
                         "version " + std::to_string(kRecordVersion),
                         "version " + std::to_string(version)));
  try {
    messages::codec::BinaryReader r(std::string_view(bytes_).substr(12), nullptr);
    const std::size_t length = r.varint();
    const std::size_t start = 12 + r.offset();
    messages::codec::BinaryReader h(r.take(length), nullptr);
    h.get(header_);
    if (!h.done()) h.fail("the header's end");
    at_ = start + length;
  } catch (const messages::codec::DecodeError& e) {
    return failure(
        error(12 + e.offset, "truncated or damaged record header", e.what, "other bytes"));
  }
  return true;
}

Result<bool> RecordReader::next(RecordBlock& block) {
  if (ended_) return false;
  try {
    messages::codec::BinaryReader r(std::string_view(bytes_).substr(at_), nullptr);
    const std::uint8_t tag = r.byte();
    if (tag == 0) {
      const std::uint64_t messages = r.varint(), blocks = r.varint();
      if (messages != messages_ || blocks != blocks_)
        return failure(
            error(at_, "damaged record: its trailer does not count what it holds",
                  std::to_string(messages_) + " messages in " + std::to_string(blocks_) + " blocks",
                  std::to_string(messages) + " messages in " + std::to_string(blocks) + " blocks"));
      if (!r.done())
        return failure(error(at_ + r.offset(), "damaged record", "the file's end after the trailer",
                             "more bytes"));
      ended_ = true;
      return false;
    }
    if (tag != 1) r.fail("a block (tag 1) or the trailer (tag 0)");
    const std::size_t length = r.varint();
    const std::size_t body = at_ + r.offset();
    const std::string_view bytes = r.take(length);
    try {
      read_block(block, bytes);
    } catch (messages::codec::DecodeError& e) {
      e.offset += body - at_;
      throw;
    }
    at_ += r.offset();
    hash_ = XXH3_64bits_withSeed(bytes.data(), bytes.size(), hash_);
    ++blocks_;
    messages_ += block.messages.size();
    return true;
  } catch (const messages::codec::DecodeError& e) {
    const bool end = at_ + e.offset >= bytes_.size() || e.what.find("ends") != std::string::npos;
    return failure(error(at_ + e.offset, end ? "truncated record" : "damaged record", e.what,
                         end ? "the end of the file" : "other bytes"));
  }
}

void RecordReader::read_block(RecordBlock& block, std::string_view bytes) {
  const std::size_t length = bytes.size();
  messages::codec::BinaryReader b(bytes, nullptr);
  b.get(block.figure);
  b.get(block.cycle);
  if (block.figure >= header_.figures.size())
    b.fail("a figure below " + std::to_string(header_.figures.size()));
  if (blocks_ > 0 && std::pair(block.cycle, block.figure) < std::pair(last_cycle_, last_figure_))
    b.fail("blocks in (cycle, figure) order");
  messages::Rational time{0};
  b.get(time);
  std::size_t count = 0;
  b.get(count);
  if (count > length) b.fail("a message count no larger than the block");
  block.messages.clear();
  for (std::size_t k = 0; k < count; ++k) {
    RecordedMessage m;
    std::uint8_t step = 0;
    b.get(step);
    if (step > static_cast<std::uint8_t>(CycleStep::stop)) b.fail("a cycle step (0 to 6)");
    m.conversation = Conversation{time, block.cycle, static_cast<CycleStep>(step), 0};
    b.get(m.conversation.slot);
    b.get(m.position);
    b.get(m.from);
    b.get(m.to);
    if (m.from >= messages::kActorCount || m.to >= messages::kActorCount)
      b.fail("actors below " + std::to_string(messages::kActorCount));
    b.get(m.type);
    if (m.type >= messages::kMessageTypes)
      b.fail("a message type below " + std::to_string(messages::kMessageTypes));
    b.get(m.receipt_order);
    m.fields = b.take(b.varint());
    block.messages.push_back(m);
  }
  if (!b.done()) b.fail("the block's end");
  last_cycle_ = block.cycle;
  last_figure_ = block.figure;
}

}  // namespace labansim::actors
