#include "actors/record_sink.hpp"

#include "messages/codec.hpp"

namespace labansim::actors {

void Record::write(std::span<const RecordedMessage> messages, std::uint64_t) {
  for (const RecordedMessage& m : messages) {
    Stored s{m, bytes_.size()};
    s.message.fields = {};
    bytes_.append(m.fields);
    messages_.push_back(s);
    if (m.receipt_order != 0) ++receipts_;
  }
}

RecordedMessage Record::operator[](std::size_t k) const {
  RecordedMessage m = messages_[k].message;
  const std::size_t end = k + 1 < messages_.size() ? messages_[k + 1].offset : bytes_.size();
  m.fields = std::string_view(bytes_).substr(messages_[k].offset, end - messages_[k].offset);
  return m;
}

std::vector<RecordEntry> Record::entries() const {
  std::vector<RecordEntry> out;
  out.reserve(messages_.size());
  std::uint64_t sequence = 0;
  for (std::size_t k = 0; k < messages_.size(); ++k) {
    const RecordedMessage m = (*this)[k];
    RecordEntry r;
    r.sequence = ++sequence;
    r.time = m.conversation.time;
    r.cycle = m.conversation.cycle;
    r.step = m.conversation.step;
    r.slot = m.conversation.slot;
    r.position = m.position;
    r.from = m.from;
    r.to = m.to;
    auto decoded = messages::decode(m.fields, m.type, nullptr);
    if (decoded) {
      r.type = std::string(messages::type_name(decoded.value()));
      messages::append_json(decoded.value(), r.payload);
    }
    if (m.receipt_order != 0) {
      r.receipt_order = m.receipt_order;
      r.receipt_sequence = ++sequence;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace labansim::actors
