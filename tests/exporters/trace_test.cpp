// The Chrome trace: parsed back with nlohmann_json and checked event by event.
#include "exporters/trace.hpp"

#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace labansim::exporters {
namespace {

using messages::Rational;
using nlohmann::json;

/// Two cycles of one figure and a message from the shared clock; the routing point's record.
std::vector<MessageRecord> sample_records() {
  std::vector<MessageRecord> r;
  auto add = [&](MessagePhase phase, std::uint64_t message, Rational time, std::uint64_t cycle,
                 ActorId from, ActorId to, std::string type, std::string payload) {
    MessageRecord m;
    m.sequence = r.size();
    m.phase = phase;
    m.message = phase == MessagePhase::sent ? m.sequence : message;
    m.time = time;
    m.cycle = cycle;
    m.sender = std::move(from);
    m.receiver = std::move(to);
    m.type = std::move(type);
    m.payload = std::move(payload);
    r.push_back(m);
  };
  const ActorId clock{"", "clock"};
  const ActorId monitor{"dancer", "monitor"};
  const ActorId wrist{"dancer", "right_wrist"};
  for (std::uint64_t c = 0; c < 2; ++c) {
    const Rational t(static_cast<std::int64_t>(c), 25);
    const std::uint64_t base = r.size();
    add(MessagePhase::sent, 0, t, c, clock, monitor, "Tick",
        R"({"cycle":)" + std::to_string(c) + "}");
    add(MessagePhase::handled, base, t, c, clock, monitor, "Tick", "");
    add(MessagePhase::sent, 0, t, c, monitor, wrist, "Step", R"({"interval":"1/25"})");
    add(MessagePhase::handled, base + 2, t, c, monitor, wrist, "Step", "");
    add(MessagePhase::sent, 0, t, c, wrist, monitor, "Move", "not json");
    add(MessagePhase::handled, base + 4, t, c, wrist, monitor, "Move", "");
  }
  // A receipt whose send is not in the record (it began before recording): no flow.
  add(MessagePhase::handled, 999, Rational(2, 25), 2, wrist, monitor, "Move", "");
  return r;
}

json trace_of(const std::vector<MessageRecord>& records) {
  std::ostringstream out;
  write_trace(out, records);
  return json::parse(out.str());
}

TEST(Trace, MetadataNamesEveryNetworkAndActor) {
  const json t = trace_of(sample_records());
  ASSERT_TRUE(t.contains("traceEvents"));
  EXPECT_EQ(t["displayTimeUnit"], "ms");
  std::map<int, std::string> processes;
  std::map<std::pair<int, int>, std::string> threads;
  for (const json& e : t["traceEvents"]) {
    if (e["ph"] != "M") continue;
    if (e["name"] == "process_name") processes[e["pid"]] = e["args"]["name"];
    if (e["name"] == "thread_name") threads[{e["pid"], e["tid"]}] = e["args"]["name"];
  }
  EXPECT_EQ(processes, (std::map<int, std::string>{{1, "score"}, {2, "dancer"}}));
  EXPECT_EQ(threads.size(), 3u);
  EXPECT_EQ(threads[std::make_pair(1, 1)], "clock");
  EXPECT_EQ(threads[std::make_pair(2, 2)], "monitor");
  EXPECT_EQ(threads[std::make_pair(2, 3)], "right_wrist");
}

TEST(Trace, ASlicePerRecordOnItsActorsTrackOnTheSimulationTimeAxis) {
  const auto records = sample_records();
  const json t = trace_of(records);
  std::vector<json> slices;
  for (const json& e : t["traceEvents"]) {
    if (e["ph"] == "X") slices.push_back(e);
  }
  ASSERT_EQ(slices.size(), records.size());
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const json& s = slices[i];
    EXPECT_EQ(s["args"]["sequence"], records[i].sequence);
    EXPECT_EQ(s["args"]["phase"], records[i].phase == MessagePhase::sent ? "sent" : "handled");
    EXPECT_EQ(s["cat"], "message");
    EXPECT_GT(s["dur"].get<double>(), 0);
    if (i > 0) {
      EXPECT_GE(s["ts"].get<double>(),
                slices[i - 1]["ts"].get<double>() + slices[i - 1]["dur"].get<double>());
    }
  }
  // 1 time unit = 1e6 us: cycle 1 (time 1/25) begins at 40000 us, six records share it.
  EXPECT_DOUBLE_EQ(slices[6]["ts"].get<double>(), 40000.0);
  EXPECT_DOUBLE_EQ(slices[7]["ts"].get<double>(), 40000.0 + 40000.0 / 6);
  EXPECT_EQ(slices[6]["args"]["time"], "1/25");
  // The handler's track: a Step is handled on right_wrist, sent from monitor.
  EXPECT_EQ(slices[3]["name"], "Step");
  EXPECT_EQ(slices[3]["tid"], 3);
  EXPECT_EQ(slices[2]["name"], "send Step");
  EXPECT_EQ(slices[2]["tid"], 2);
  // Payloads: JSON kept as JSON, anything else as a string.
  EXPECT_EQ(slices[2]["args"]["payload"]["interval"], "1/25");
  EXPECT_EQ(slices[4]["args"]["payload"], "not json");
  EXPECT_FALSE(slices[3]["args"].contains("payload"));
}

TEST(Trace, EveryFlowGoesFromASendSliceToItsReceiptSlice) {
  const json t = trace_of(sample_records());
  struct Slice {
    double begin, end;
    int pid, tid;
  };
  std::vector<Slice> slices;
  std::map<std::uint64_t, json> starts;
  std::map<std::uint64_t, json> finishes;
  for (const json& e : t["traceEvents"]) {
    if (e["ph"] == "X") {
      slices.push_back(
          {e["ts"], e["ts"].get<double>() + e["dur"].get<double>(), e["pid"], e["tid"]});
    }
    if (e["ph"] == "s") {
      EXPECT_TRUE(starts.emplace(e["id"], e).second);
    }
    if (e["ph"] == "f") {
      EXPECT_EQ(e["bp"], "e");
      EXPECT_TRUE(finishes.emplace(e["id"], e).second);
    }
  }
  ASSERT_EQ(starts.size(), 6u);  // the receipt without its send has no flow
  ASSERT_EQ(finishes.size(), 6u);
  auto inside_a_slice = [&](const json& e) {
    for (const Slice& s : slices) {
      const double ts = e["ts"];
      if (s.pid == e["pid"] && s.tid == e["tid"] && s.begin <= ts && ts <= s.end) return true;
    }
    return false;
  };
  // Each flow point has its slice's ts, pid, tid and category (DevTools' trace engine binds
  // a flow to such a slice only).
  auto at_a_slice_start = [&](const json& e) {
    for (const json& x : t["traceEvents"]) {
      if (x["ph"] == "X" && x["ts"] == e["ts"] && x["pid"] == e["pid"] && x["tid"] == e["tid"] &&
          x["cat"] == e["cat"])
        return true;
    }
    return false;
  };
  for (const auto& [id, s] : starts) {
    ASSERT_TRUE(finishes.count(id)) << id;
    const json& f = finishes.at(id);
    EXPECT_TRUE(at_a_slice_start(s)) << s.dump();
    EXPECT_TRUE(at_a_slice_start(f)) << f.dump();
    EXPECT_LT(s["ts"].get<double>(), f["ts"].get<double>());
    EXPECT_TRUE(inside_a_slice(s)) << s.dump();
    EXPECT_TRUE(inside_a_slice(f)) << f.dump();
  }
}

TEST(Trace, TheTimeUnitIsAnOptionAndTheOutputDeterministic) {
  const auto records = sample_records();
  std::ostringstream a;
  std::ostringstream b;
  write_trace(a, records, TraceOptions{1000.0, {}});
  write_trace(b, records, TraceOptions{1000.0, {}});
  EXPECT_EQ(a.str(), b.str());
  const json t = json::parse(a.str());
  for (const json& e : t["traceEvents"]) {
    if (e["ph"] == "X" && e["args"]["sequence"] == 6) {
      EXPECT_DOUBLE_EQ(e["ts"].get<double>(), 40.0);
    }
  }
}

TEST(Trace, TheRunsOptionsGoIntoItsMetadata) {
  std::ostringstream out;
  TraceOptions o;
  o.metadata = {{"policy", "\"paper\""}, {"threads", "2"}};
  write_trace(out, sample_records(), o);
  const json t = json::parse(out.str());
  EXPECT_EQ(t["otherData"]["policy"], "paper");
  EXPECT_EQ(t["otherData"]["threads"], 2);
  EXPECT_EQ(t["otherData"]["generator"], "labansim");
}

TEST(Trace, AnEmptyRecordIsAValidTrace) {
  const json t = trace_of({});
  EXPECT_TRUE(t["traceEvents"].is_array());
  EXPECT_TRUE(t["traceEvents"].empty());
}

}  // namespace
}  // namespace labansim::exporters
