#pragma once
// §4.1 instruction streams of a joint processor and §6 the progression stream, with their
// durations computed exactly.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "messages/instructions.hpp"
#include "messages/placement_modifier.hpp"

namespace labansim::messages {

/// §4.1 `substream = sequence instruction`: timing is the sum of its durations.
struct Substream {
  std::vector<Instruction> instructions;

  bool operator==(const Substream&) const = default;
};

/// §4.1 `concurrency = sequence substream`: §2.3 "all substreams of a concurrency block must
/// fill the same duration interval" (checked by the validator, not by the type).
struct Concurrency {
  std::vector<Substream> substreams;

  bool operator==(const Concurrency&) const = default;
};

/// One element of a stream: §4.1 `(substream, concurrency)`.
using StreamElement = std::variant<Substream, Concurrency>;

/// §4.1 `stream = sequence (substream, concurrency)`: elements follow each other without gaps.
struct Stream {
  std::vector<StreamElement> elements;

  bool operator==(const Stream&) const = default;
};

/// §6 `agent: (joint, whole body)`.
using Agent = std::variant<JointName, WholeBody>;

/// §6 `progression instruction = (agent: (joint, whole body); start: rational; action:
/// concurrency)`: `start` is absolute (§2.4: "the absolute time at which the instruction is to
/// be executed").
struct ProgressionInstruction {
  Agent agent;
  Rational start{0};
  Concurrency action;

  bool operator==(const ProgressionInstruction&) const = default;
};

/// §6 `progression stream = sequence progression instruction`.
struct ProgressionStream {
  std::vector<ProgressionInstruction> instructions;

  bool operator==(const ProgressionStream&) const = default;
};

/// The duration field of any instruction.
Rational duration_of(const Instruction& instruction);
/// The instruction's kind as the record and the report name it: "direction", "revolution",
/// "facing", "shape" or "null".
std::string_view kind_name(const Instruction& instruction);
/// "<kind> <duration>" ("direction 1", "revolution 1/2"): the instruction as the report and the
/// record summarise it.
std::string summary(const Instruction& instruction);
/// The sum of a substream's durations; nullopt on overflow.
std::optional<Rational> total_duration(const Substream& substream);
/// A concurrency's duration: that of its first substream (0 when empty); nullopt on overflow.
/// Equality of the substreams' totals is the validator's business.
std::optional<Rational> total_duration(const Concurrency& concurrency);
/// The sum over a stream's elements; nullopt on overflow.
std::optional<Rational> total_duration(const Stream& stream);

}  // namespace labansim::messages
