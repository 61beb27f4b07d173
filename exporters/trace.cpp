#include "exporters/trace.hpp"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "exporters/number_format.hpp"

namespace labansim::exporters {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kSliceShare = 0.8;

using messages::to_double;

/// pid per network and tid per actor, numbered from 1 in order of first appearance.
class Tracks {
 public:
  std::pair<int, int> of(const ActorId& a) {
    auto [p, new_process] = pids_.try_emplace(a.network, static_cast<int>(pids_.size()) + 1);
    if (new_process) processes_.push_back(a.network);
    auto [t, new_thread] = tids_.try_emplace(a, static_cast<int>(tids_.size()) + 1);
    if (new_thread) threads_.push_back(a);
    return {p->second, t->second};
  }
  const std::vector<std::string>& processes() const { return processes_; }
  const std::vector<ActorId>& threads() const { return threads_; }
  int pid(const std::string& network) const { return pids_.at(network); }
  int tid(const ActorId& a) const { return tids_.at(a); }

 private:
  struct Less {
    bool operator()(const ActorId& a, const ActorId& b) const {
      return std::tie(a.network, a.actor) < std::tie(b.network, b.actor);
    }
  };
  std::map<std::string, int> pids_;
  std::map<ActorId, int, Less> tids_;
  std::vector<std::string> processes_;
  std::vector<ActorId> threads_;
};

/// The start (us) and share (us) of every record on the time axis.
std::vector<std::pair<double, double>> layout(std::span<const MessageRecord> records,
                                              double us_per_unit) {
  std::vector<std::pair<double, double>> out(records.size());
  // Groups of consecutive records at one time.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end)
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (i == 0 || records[i].time != records[i - 1].time) groups.emplace_back(i, i);
    groups.back().second = i + 1;
  }
  double previous_span = us_per_unit;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto [begin, end] = groups[g];
    const double start = to_double(records[begin].time) * us_per_unit;
    double span = previous_span;
    if (g + 1 < groups.size()) {
      span = to_double(records[groups[g + 1].first].time) * us_per_unit - start;
      if (span <= 0) span = previous_span;  // time went backwards: a caller's error, kept legible
    }
    previous_span = span;
    const double share = span / static_cast<double>(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      out[i] = {start + share * static_cast<double>(i - begin), share};
    }
  }
  return out;
}

std::string actor_text(const ActorId& a) {
  return a.network.empty() ? a.actor : a.network + "/" + a.actor;
}

Json payload_of(const std::string& text) {
  if (text.empty()) return Json();
  Json parsed = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return Json(text);
  return parsed;
}

void emit(std::ostream& out, bool& first, const Json& event) {
  out << (first ? "\n" : ",\n") << event.dump();
  first = false;
}

}  // namespace

void write_trace(std::ostream& out, std::span<const MessageRecord> records,
                 const TraceOptions& options) {
  const auto times = layout(records, options.microseconds_per_time_unit);
  // Which sends have a receipt in the record, and which receipts a send: flows for those only.
  std::set<std::uint64_t> sends;
  std::set<std::uint64_t> handled;
  for (const MessageRecord& r : records) {
    if (r.phase == MessagePhase::sent) sends.insert(r.message);
  }
  for (const MessageRecord& r : records) {
    if (r.phase == MessagePhase::handled && sends.count(r.message)) handled.insert(r.message);
  }
  Tracks tracks;
  for (const MessageRecord& r : records) {
    tracks.of(r.sender);
    tracks.of(r.receiver);
  }

  Json other;
  other["generator"] = "labansim";
  other["time_axis"] =
      "1 simulation time unit = " + number_text(options.microseconds_per_time_unit, 3) +
      " us; records of one time spread evenly up to the next";
  if (!options.policy.empty()) other["policy"] = options.policy;
  out << "{\"displayTimeUnit\":\"ms\",\"otherData\":" << other.dump() << ",\"traceEvents\":[";
  bool first = true;
  for (std::size_t p = 0; p < tracks.processes().size(); ++p) {
    const std::string& network = tracks.processes()[p];
    const int pid = tracks.pid(network);
    emit(out, first,
         Json{{"name", "process_name"},
              {"ph", "M"},
              {"pid", pid},
              {"tid", 0},
              {"args", {{"name", network.empty() ? std::string("score") : network}}}});
    emit(out, first,
         Json{{"name", "process_sort_index"},
              {"ph", "M"},
              {"pid", pid},
              {"tid", 0},
              {"args", {{"sort_index", pid}}}});
  }
  for (const ActorId& a : tracks.threads()) {
    const int pid = tracks.pid(a.network);
    const int tid = tracks.tid(a);
    emit(out, first,
         Json{{"name", "thread_name"},
              {"ph", "M"},
              {"pid", pid},
              {"tid", tid},
              {"args", {{"name", a.actor}}}});
    emit(out, first,
         Json{{"name", "thread_sort_index"},
              {"ph", "M"},
              {"pid", pid},
              {"tid", tid},
              {"args", {{"sort_index", tid}}}});
  }
  for (std::size_t i = 0; i < records.size(); ++i) {
    const MessageRecord& r = records[i];
    const bool sent = r.phase == MessagePhase::sent;
    const ActorId& actor = sent ? r.sender : r.receiver;
    const auto [pid, tid] = tracks.of(actor);
    const double ts = times[i].first;
    const double dur = times[i].second * kSliceShare;
    Json args{{"sequence", r.sequence},
              {"message", r.message},
              {"cycle", r.cycle},
              {"time", messages::to_string(r.time)},
              {"from", actor_text(r.sender)},
              {"to", actor_text(r.receiver)}};
    if (!sent) args["receipt_order"] = r.receipt_order;
    if (!r.payload.empty()) args["payload"] = payload_of(r.payload);
    emit(out, first,
         Json{{"name", sent ? "send " + r.type : r.type},
              {"cat", sent ? "sent" : "handled"},
              {"ph", "X"},
              {"ts", ts},
              {"dur", dur},
              {"pid", pid},
              {"tid", tid},
              {"args", std::move(args)}});
    if (!handled.count(r.message)) continue;
    // The arrow: from the middle of the send slice to the middle of the handling slice.
    Json flow{{"name", "message"}, {"cat", "message"},   {"ph", sent ? "s" : "f"},
              {"id", r.message},   {"ts", ts + dur / 2}, {"pid", pid},
              {"tid", tid}};
    if (!sent) flow["bp"] = "e";
    emit(out, first, flow);
  }
  out << "\n]}\n";
}

}  // namespace labansim::exporters
