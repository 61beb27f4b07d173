#include "exporters/trace.hpp"

#include <charconv>
#include <set>

#include "exporters/json_text.hpp"
#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

constexpr double kSliceShare = 0.8;

void append_double(std::string& out, double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

std::string actor_text(const ActorId& a) {
  return a.network.empty() ? a.actor : a.network + "/" + a.actor;
}

// A payload that is a JSON object is written as is, anything else as a string.
void append_payload(std::string& out, const std::string& text) {
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}') {
    out += text;
  } else {
    append_json_string(out, text);
  }
}

}  // namespace

TraceWriter::TraceWriter(std::ostream& out, const TraceOptions& options)
    : out_(out), options_(options), previous_span_(options.microseconds_per_time_unit) {
  std::string head =
      "{\"displayTimeUnit\":\"ms\",\"otherData\":{\"generator\":\"labansim\",\"time_axis\":";
  append_json_string(
      head, "1 simulation time unit = " + number_text(options.microseconds_per_time_unit, 3) +
                " us; records of one time spread evenly up to the next");
  for (const auto& [name, value] : options.metadata) {
    head += ',';
    append_json_string(head, name);
    head += ':' + value;
  }
  head += "},\"traceEvents\":[";
  out_ << head;
}

TraceWriter::Track TraceWriter::track(const ActorId& a) {
  auto [p, new_process] = pids_.try_emplace(a.network, static_cast<int>(pids_.size()) + 1);
  auto [t, new_thread] =
      tids_.try_emplace({a.network, a.actor}, static_cast<int>(tids_.size()) + 1);
  const std::string pid = std::to_string(p->second), tid = std::to_string(t->second);
  if (new_process) {
    line_ =
        "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":" + pid + ",\"tid\":0,\"args\":{\"name\":";
    append_json_string(line_, a.network.empty() ? std::string("score") : a.network);
    line_ += "}},\n{\"name\":\"process_sort_index\",\"ph\":\"M\",\"pid\":" + pid +
             ",\"tid\":0,\"args\":{\"sort_index\":" + pid + "}}";
    out_ << (first_ ? "\n" : ",\n") << line_;
    first_ = false;
  }
  if (new_thread) {
    line_ = "{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":" + pid + ",\"tid\":" + tid +
            ",\"args\":{\"name\":";
    append_json_string(line_, a.actor);
    line_ += "}},\n{\"name\":\"thread_sort_index\",\"ph\":\"M\",\"pid\":" + pid +
             ",\"tid\":" + tid + ",\"args\":{\"sort_index\":" + tid + "}}";
    out_ << (first_ ? "\n" : ",\n") << line_;
    first_ = false;
  }
  return {p->second, t->second};
}

void TraceWriter::add(MessageRecord r) {
  if (!held_.empty() && r.time != held_.front().time) {
    double span = (messages::to_double(r.time) - messages::to_double(held_.front().time)) *
                  options_.microseconds_per_time_unit;
    if (span <= 0) span = previous_span_;  // time went backwards: a caller's error, kept legible
    flush(span);
  }
  track(r.sender);
  track(r.receiver);
  held_.push_back(std::move(r));
}

void TraceWriter::finish() {
  flush(previous_span_);
  out_ << "\n]}\n";
}

void TraceWriter::flush(double span) {
  if (held_.empty()) return;
  previous_span_ = span;
  const double start =
      messages::to_double(held_.front().time) * options_.microseconds_per_time_unit;
  const double share = span / static_cast<double>(held_.size());
  // Flows: a send whose receipt is held too.
  std::set<std::uint64_t> sent, handled;
  for (const MessageRecord& r : held_) {
    if (r.phase == MessagePhase::sent)
      sent.insert(r.message);
    else if (sent.count(r.message))
      handled.insert(r.message);
  }
  for (std::size_t i = 0; i < held_.size(); ++i)
    slice(held_[i], start + share * static_cast<double>(i), share * kSliceShare,
          handled.count(held_[i].message) > 0);
  held_.clear();
}

void TraceWriter::slice(const MessageRecord& r, double ts, double dur, bool flow) {
  const bool sent = r.phase == MessagePhase::sent;
  const Track t = track(sent ? r.sender : r.receiver);
  std::string place = ",\"ts\":";
  append_double(place, ts);
  place += ",\"pid\":" + std::to_string(t.pid) + ",\"tid\":" + std::to_string(t.tid);
  line_ = "{\"name\":";
  append_json_string(line_, sent ? "send " + r.type : r.type);
  line_ += ",\"cat\":\"message\",\"ph\":\"X\"" + place + ",\"dur\":";
  append_double(line_, dur);
  line_ += ",\"args\":{\"phase\":\"" + std::string(sent ? "sent" : "handled") +
           "\",\"sequence\":" + std::to_string(r.sequence) +
           ",\"message\":" + std::to_string(r.message) + ",\"cycle\":" + std::to_string(r.cycle) +
           ",\"time\":\"" + messages::to_string(r.time) + "\",\"from\":";
  append_json_string(line_, actor_text(r.sender));
  line_ += ",\"to\":";
  append_json_string(line_, actor_text(r.receiver));
  if (!sent) line_ += ",\"receipt_order\":" + std::to_string(r.receipt_order);
  if (!r.payload.empty()) {
    line_ += ",\"payload\":";
    append_payload(line_, r.payload);
  }
  line_ += "}}";
  if (flow) {
    // The arrow's ends bind to the slices (same ts, pid, tid and category).
    line_ += ",\n{\"name\":\"message\",\"cat\":\"message\",\"ph\":\"" +
             std::string(sent ? "s" : "f") + "\",\"id\":" + std::to_string(r.message) + place +
             (sent ? "}" : ",\"bp\":\"e\"}");
  }
  out_ << (first_ ? "\n" : ",\n") << line_;
  first_ = false;
}

void write_trace(std::ostream& out, std::span<const MessageRecord> records,
                 const TraceOptions& options) {
  TraceWriter w(out, options);
  for (const MessageRecord& r : records) w.add(r);
  w.finish();
}

}  // namespace labansim::exporters
