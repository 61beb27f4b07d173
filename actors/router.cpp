#include "actors/router.hpp"

#include <algorithm>
#include <tuple>

namespace labansim::actors {
namespace {

// A lock only when actors run on several OS threads: on one thread the fibers never preempt
// one another between the router's statements.
class MaybeLock {
 public:
  MaybeLock(std::mutex& m, bool lock) : m_(lock ? &m : nullptr) {
    if (m_) m_->lock();
  }
  ~MaybeLock() {
    if (m_) m_->unlock();
  }
  MaybeLock(const MaybeLock&) = delete;
  MaybeLock& operator=(const MaybeLock&) = delete;

 private:
  std::mutex* m_;
};

}  // namespace

Router::Router(std::size_t actors, bool record, bool concurrent)
    : pool_(concurrent), record_(record), concurrent_(concurrent), taken_(actors, 0) {
  for (std::size_t i = 0; i < actors; ++i)
    mailboxes_.push_back(std::make_unique<Mailbox>(concurrent, actors));
}

void Router::send(Letter&& l) {
  if (!concurrent_ && !record_) {  // one thread, no record: count, rank, deliver
    ++count_;
    l->position = next_position(l->conversation);
    if (gate_ != nullptr) return gate_->hold(std::move(l));
    Mailbox& to = *mailboxes_[l->to];
    to.push(std::move(l));
    return;
  }
  {
    MaybeLock lock(mutex_, concurrent_);
    ++count_;
    l->position = next_position(l->conversation);
    if (record_) {
      record_data_.sent_.push_back(Record::Sent{l->conversation, l->position, l->from, l->to,
                                                recorded_payload(l->message, record_data_.lists_)});
    }
  }
  if (gate_ != nullptr) return gate_->hold(std::move(l));
  Mailbox& to = *mailboxes_[l->to];
  to.push(std::move(l));
}

Letter Router::take(messages::ActorId self, std::optional<messages::ActorId> from) {
  Letter l = mailboxes_[self]->pop(from);
  if (!concurrent_ && !record_) {
    ++taken_[self];
    return l;
  }
  MaybeLock lock(mutex_, concurrent_);
  const std::uint64_t order = ++taken_[self];
  if (record_) {
    const Conversation& c = l->conversation;
    record_data_.received_.push_back(Record::Received{c.cycle, c.step, c.slot, l->position, order});
  }
  return l;
}

Record Router::take_record() {
  MaybeLock lock(mutex_, concurrent_);
  return std::move(record_data_);
}

std::vector<RecordEntry> Record::entries() const {
  using Key = std::tuple<std::uint64_t, CycleStep, std::uint32_t, std::uint32_t>;
  std::vector<std::size_t> order(sent_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto key = [&](std::size_t i) {
    const Sent& s = sent_[i];
    return Key{s.conversation.cycle, s.conversation.step, s.conversation.slot, s.position};
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<std::pair<Key, std::uint64_t>> receipts;
  receipts.reserve(received_.size());
  for (std::size_t i = 0; i < received_.size(); ++i) {
    const Received& r = received_[i];
    receipts.emplace_back(Key{r.cycle, r.step, r.slot, r.position}, r.order);
  }
  std::sort(receipts.begin(), receipts.end());
  std::vector<RecordEntry> out;
  out.reserve(order.size());
  // Sequences: each send, then its receipt when it was taken.
  std::uint64_t sequence = 0;
  for (std::size_t i : order) {
    const Sent& s = sent_[i];
    RecordEntry r;
    r.sequence = ++sequence;
    r.time = s.conversation.time;
    r.cycle = s.conversation.cycle;
    r.step = s.conversation.step;
    r.slot = s.conversation.slot;
    r.position = s.position;
    r.from = s.from;
    r.to = s.to;
    r.type = std::string(recorded_type(s.payload));
    r.payload = recorded_json(s.payload, lists_);
    const auto it = std::lower_bound(receipts.begin(), receipts.end(),
                                     std::pair<Key, std::uint64_t>{key(i), 0});
    if (it != receipts.end() && it->first == key(i)) {
      r.receipt_order = it->second;
      r.receipt_sequence = ++sequence;
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::size_t Router::message_count() const {
  MaybeLock lock(mutex_, concurrent_);
  return count_;
}

}  // namespace labansim::actors
