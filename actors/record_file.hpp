#pragma once
// The record file (`labansim run --record RUN.lsr`, docs/record.md): a header saying what run
// it is, then every figure's record cycle by cycle, written while the simulation runs
// (`RecordWriter`, one RecordSink per figure), and read back block by block (`RecordReader`).
// Layout: the magic "LABANREC", the format version (4 bytes, little-endian), the header
// (a varint length, then its fields in the codec's binary), the blocks (tag 1, a varint length,
// then figure, cycle, time, count and the messages), and a trailer (tag 0, the number of
// messages and of blocks). Blocks come in (cycle, figure) order.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "actors/record_sink.hpp"
#include "body/data_base.hpp"
#include "support/result.hpp"

namespace labansim::actors {

inline constexpr char kRecordMagic[8] = {'L', 'A', 'B', 'A', 'N', 'R', 'E', 'C'};
inline constexpr std::uint32_t kRecordVersion = 1;

/// A figure of the recorded score: its name and what its body was made of.
struct RecordFigure {
  std::string name;
  /// body_hash of the figure's standard body.
  std::uint64_t body_hash = 0;
  /// The text of the figure's body file (nullopt: none, the default body).
  std::optional<std::string> body_file;
};
/// What a record says of its run: enough to run it again and to check that it is the run of
/// a given score.
struct RecordHeader {
  std::string labansim_version;
  /// The score as given on the command line, its text and its hash (score_hash).
  std::string score_path;
  std::string score_text;
  std::uint64_t score_hash = 0;
  /// Every option that changes the run, as given (docs/cli.md): --rate (thousandths of a
  /// frame per second, 0: the score's), --bpm (thousandths, 0: LINTEL's), --policy, --easing,
  /// --shape-paths, --threads.
  std::uint64_t rate_thousandths = 0;
  std::uint64_t bpm_thousandths = 0;
  std::string policy;
  /// --seed (the `random` policy's).
  std::uint64_t seed = 1;
  std::string easing;
  std::string shape_paths;
  std::uint32_t threads = 1;
  /// What the run took from the score and the options.
  messages::Rational frame_rate{25};
  messages::Rational seconds_per_unit{1};
  std::vector<RecordFigure> figures;
};
/// The hash of a score's text (XXH3, 64 bits).
std::uint64_t text_hash(std::string_view text);
/// The hash of a standard body: its dimensions, masses, limits and position.
std::uint64_t body_hash(const body::BodyDataBase& standard);
/// The header's fields as one JSON object.
std::string header_json(const RecordHeader& h);

/// Writes a record file to `out` as the figures' routers hand their cycles over: the header
/// at once, each block as soon as every figure's record has passed its cycle, the trailer at
/// the last figure's finish. Safe to call from the figures' threads.
class RecordWriter {
 public:
  RecordWriter(std::ostream& out, const RecordHeader& header);
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;
  ~RecordWriter();
  /// Figure `f`'s sink (f < header.figures.size()).
  RecordSink* figure(std::size_t f);
  /// Messages written so far.
  std::uint64_t messages() const { return messages_; }

 private:
  class FigureSink;
  struct Block {
    std::uint64_t cycle;
    std::string bytes;
  };
  void add(std::size_t figure, std::span<const RecordedMessage> messages, std::uint64_t through);
  void finish(std::size_t figure);
  void drain();

  std::ostream& out_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<FigureSink>> sinks_;
  std::vector<std::vector<Block>> queued_;  // per figure, in cycle order
  std::vector<std::uint64_t> through_;      // per figure: cycles handed over so far
  std::vector<bool> finished_;
  std::uint64_t messages_ = 0;
  std::uint64_t blocks_ = 0;
  std::string scratch_;
};

/// One block of a record: one figure's messages of one cycle.
struct RecordBlock {
  std::size_t figure = 0;
  std::uint64_t cycle = 0;
  /// Their `fields` point into the reader's bytes (valid while the reader lives).
  std::vector<RecordedMessage> messages;
};

/// Reads a record file block by block. Every error names the file and the byte, with what
/// was expected there and what was found.
class RecordReader {
 public:
  /// Opens `path` and reads its header.
  static Result<std::unique_ptr<RecordReader>> open(const std::string& path);
  /// Reads a record held in memory (`name` names it in diagnostics).
  static Result<std::unique_ptr<RecordReader>> from_bytes(std::string bytes, std::string name);
  const RecordHeader& header() const { return header_; }
  /// The next block into `block`; false after the last one (the trailer checked).
  Result<bool> next(RecordBlock& block);
  /// The hash of the blocks read so far (each block's bytes in turn, XXH3 seeded with the hash
  /// before it): after the last block, the record's messages without its header, which names
  /// the machine's paths and the version (docs/record.md "Golden records").
  std::uint64_t hash() const { return hash_; }
  /// Where `part` (a message's fields) begins in the file.
  std::size_t offset_of(std::string_view part) const {
    return static_cast<std::size_t>(part.data() - bytes_.data());
  }

 private:
  RecordReader() = default;
  Result<bool> read_header();
  /// Decodes a block's `bytes` (throws messages::codec::DecodeError, offsets in the block).
  void read_block(RecordBlock& block, std::string_view bytes);
  Diagnostics error(std::size_t at, std::string message, std::string expected,
                    std::string found) const;

  std::string name_;
  std::string bytes_;
  std::size_t at_ = 0;
  RecordHeader header_;
  std::uint64_t messages_ = 0, blocks_ = 0;
  std::uint64_t last_cycle_ = 0;
  std::size_t last_figure_ = 0;
  bool ended_ = false;
  std::uint64_t hash_ = 0;
};

}  // namespace labansim::actors
