#pragma once
// §4.1 sequence control of a joint processor: `program counter = sequence (delay: rational;
// association: substream)`. Initially one counter with delay zero. At the start of a cycle,
// for each counter whose delay is zero: fetch and interpret the next instruction of its
// substream, add its duration to the delay, delete it; repeat until the delay is non-zero.
// When a substream (or a concurrency) is used up, the counters are replaced by a new set, one
// per substream of the next stream element; at the end of the stream the processor is dormant.
#include <optional>
#include <vector>

#include "messages/stream.hpp"

namespace labansim::actors {

class ProgramCounters {
 public:
  /// The stream must outlive the counters.
  explicit ProgramCounters(const messages::Stream& stream);
  /// The counters of a stream of one concurrency (§6: a progression instruction's action),
  /// read in place: `only` must outlive the counters.
  explicit ProgramCounters(const messages::Concurrency& only);

  /// Subtracts a simulation interval from every delay (§4.1: "every program counter delay is
  /// then decremented by the simulation interval"). The interval never exceeds the shortest
  /// non-zero delay.
  void advance(const messages::Rational& interval);
  /// Fetches every instruction due now, in stream order (substream by substream).
  std::vector<const messages::Instruction*> fetch();
  /// The shortest non-zero delay among the counters; nullopt when dormant.
  std::optional<messages::Rational> shortest_delay() const;
  /// §4.1 1.2: the end of the entire stream has been reached.
  bool dormant() const { return dormant_; }

 private:
  struct Counter {
    messages::Rational delay{0};
    const messages::Substream* substream = nullptr;
    std::size_t next = 0;
  };
  bool open_next_element();
  void open(const messages::Concurrency& c);

  const std::vector<messages::StreamElement>* elements_ = nullptr;
  const messages::Concurrency* only_ = nullptr;  // the stream of one concurrency
  std::size_t element_ = 0;
  std::vector<Counter> counters_;
  bool dormant_ = false;
};

}  // namespace labansim::actors
