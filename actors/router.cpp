#include "actors/router.hpp"

#include <algorithm>
#include <tuple>

#include "actors/log.hpp"
#include "actors/step_name.hpp"
#include "messages/actor_name.hpp"
#include "messages/codec.hpp"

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

// `trace` level: every message, as it is sent (docs/cli.md "Logs").
void log_message(const Envelope& l) {
  std::string fields;
  messages::append_json(l.message, fields);
  log::write(log::Level::trace,
             "cycle " + std::to_string(l.conversation.cycle) + " (time " +
                 messages::to_string(l.conversation.time) + ") step " +
                 std::string(step_name(l.conversation.step)) + " slot " +
                 std::to_string(l.conversation.slot) + " position " + std::to_string(l.position) +
                 ": " + messages::actor_name(l.from) + " -> " + messages::actor_name(l.to) + " " +
                 std::string(messages::type_name(l.message)) + " " + fields);
}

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
    if (log::enabled(log::Level::trace)) log_message(*l);
    if (gate_ != nullptr) return gate_->hold(std::move(l));
    Mailbox& to = *mailboxes_[l->to];
    to.push(std::move(l));
    return;
  }
  {
    MaybeLock lock(mutex_, concurrent_);
    ++count_;
    l->position = next_position(l->conversation);
    if (log::enabled(log::Level::trace)) log_message(*l);
    if (record_) {
      const Conversation& c = l->conversation;
      if (pending_.empty()) oldest_cycle_ = c.cycle;
      oldest_cycle_ = std::min(oldest_cycle_, c.cycle);
      offsets_.push_back(static_cast<std::uint32_t>(fields_.size()));
      messages::encode(l->message, fields_);
      l->serial = next_serial_;
      serials_.push_back(next_serial_++);
      pending_.push_back(RecordedMessage{
          c, l->position, l->from, l->to, static_cast<std::uint8_t>(l->message.index()), 0, {}});
      if (c.cycle > newest_cycle_) {
        newest_cycle_ = c.cycle;
        if (newest_cycle_ >= 2 && oldest_cycle_ <= newest_cycle_ - 2) flush(newest_cycle_ - 2);
      }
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
    // A message taken after its cycle was handed to the sink keeps receipt order 0 (never
    // seen: the sink gets a cycle two cycles later).
    const auto at = std::lower_bound(serials_.begin(), serials_.end(), l->serial);
    if (at != serials_.end() && *at == l->serial)
      pending_[static_cast<std::size_t>(at - serials_.begin())].receipt_order = order;
  }
  return l;
}

Record Router::take_record() {
  MaybeLock lock(mutex_, concurrent_);
  if (record_) flush(~std::uint64_t{0});
  if (sink_ != nullptr) sink_->finish();
  return std::move(own_);
}

void Router::flush(std::uint64_t through) {
  using Key = std::tuple<std::uint64_t, CycleStep, std::uint32_t, std::uint32_t>;
  const auto key = [](const RecordedMessage& m) {
    return Key{m.conversation.cycle, m.conversation.step, m.conversation.slot, m.position};
  };
  const auto fields_of = [this](std::size_t i) {
    const std::size_t end = i + 1 < offsets_.size() ? offsets_[i + 1] : fields_.size();
    return std::string_view(fields_).substr(offsets_[i], end - offsets_[i]);
  };
  // The messages of the cycles up to `through`, in the key's order.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (pending_[i].conversation.cycle <= through) order.push_back(i);
  }
  const auto by_key = [&](std::size_t a, std::size_t b) {
    return key(pending_[a]) < key(pending_[b]);
  };
  if (!std::is_sorted(order.begin(), order.end(), by_key))
    std::sort(order.begin(), order.end(), by_key);
  flushed_.clear();
  for (std::size_t i : order) {
    flushed_.push_back(pending_[i]);
    flushed_.back().fields = fields_of(i);
  }
  if (sink_ != nullptr) sink_->write(flushed_, through);
  if (keep_) own_.write(flushed_, through);
  // Keep the later cycles' messages.
  std::size_t kept = 0;
  std::string& fields = spare_fields_;
  fields.clear();
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (pending_[i].conversation.cycle <= through) continue;
    const std::string_view f = fields_of(i);
    pending_[kept] = pending_[i];
    serials_[kept] = serials_[i];
    offsets_[kept++] = static_cast<std::uint32_t>(fields.size());
    fields.append(f);
  }
  pending_.resize(kept);
  serials_.resize(kept);
  offsets_.resize(kept);
  fields_.swap(fields);
  oldest_cycle_ = through + 1;
}

std::size_t Router::message_count() const {
  MaybeLock lock(mutex_, concurrent_);
  return count_;
}

}  // namespace labansim::actors
