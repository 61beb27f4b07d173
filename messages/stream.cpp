#include "messages/stream.hpp"

namespace labansim::messages {

Rational duration_of(const Instruction& instruction) {
  return std::visit([](const auto& i) { return i.duration; }, instruction);
}

std::string_view kind_name(const Instruction& instruction) {
  static constexpr std::string_view kKinds[] = {"direction", "revolution", "facing", "shape",
                                                "null"};
  static_assert(std::size(kKinds) == std::variant_size_v<Instruction>);
  return kKinds[instruction.index()];
}

std::string summary(const Instruction& instruction) {
  return std::string(kind_name(instruction)) + " " + to_string(duration_of(instruction));
}

std::optional<Rational> total_duration(const Substream& substream) {
  Rational total{0};
  for (const auto& i : substream.instructions) {
    const auto sum = checked_add(total, duration_of(i));
    if (!sum) return std::nullopt;
    total = *sum;
  }
  return total;
}

std::optional<Rational> total_duration(const Concurrency& concurrency) {
  if (concurrency.substreams.empty()) return Rational{0};
  return total_duration(concurrency.substreams.front());
}

std::optional<Rational> total_duration(const Stream& stream) {
  Rational total{0};
  for (const auto& e : stream.elements) {
    const auto part = std::visit([](const auto& x) { return total_duration(x); }, e);
    if (!part) return std::nullopt;
    const auto sum = checked_add(total, *part);
    if (!sum) return std::nullopt;
    total = *sum;
  }
  return total;
}

}  // namespace labansim::messages
