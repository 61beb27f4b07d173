// `labansim run` as a user runs it: the §2.4 walk end to end, byte-identical outputs for any
// number of threads, and bad input refused without partial output.
#include <gtest/gtest.h>

#include "tests/app/cli_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return labansim::test::run_labansim(args); }
using labansim::test::slurp;
fs::path fresh_dir(const std::string& name) { return labansim::test::fresh_dir("run_" + name); }

const std::string kWalk = std::string(LABANSIM_SOURCE_DIR) + "/examples/walk.score";

TEST(RunCommand, AKneelsKneeIsNamedAsAKneeInTheReport) {
  // progression/kneel.cpp: the knee's floor contact, made at the kneel's end (2) and broken
  // when the rise begins (3), is the knee's, as the frames' supports name it.
  const fs::path out = fresh_dir("kneel");
  ASSERT_EQ(run("run " + std::string(LABANSIM_SOURCE_DIR) + "/examples/kneel.score --out " +
                out.string()),
            0);
  const std::string report = slurp(out / "kneel.report.txt");
  EXPECT_NE(report.find("2           kneeler  contact    left_knee:knee touches floor"),
            std::string::npos);
  EXPECT_NE(report.find("3           kneeler  contact    left_knee:knee leaves floor"),
            std::string::npos);
  EXPECT_EQ(report.find("knee:sole"), std::string::npos);
  EXPECT_NE(slurp(out / "kneel.frames.jsonl").find("\"left_knee:knee\""), std::string::npos);
}

TEST(RunCommand, TheWalkWritesEveryOutput) {
  const fs::path out = fresh_dir("walk");
  ASSERT_EQ(run("run " + kWalk + " --out " + out.string() + " --trace " +
                (out / "walk.trace.json").string()),
            0);
  for (const char* f : {"walk.frames.jsonl", "walk.bvh", "walk.report.txt", "walk.trace.json"}) {
    EXPECT_GT(fs::file_size(out / f), 100u) << f;
  }
  // 2 time units at 25 frames per second: 51 frames, one line each.
  const std::string frames = slurp(out / "walk.frames.jsonl");
  EXPECT_EQ(std::count(frames.begin(), frames.end(), '\n'), 51);
  EXPECT_EQ(slurp(out / "walk.bvh").rfind("HIERARCHY\nROOT center_hip\n{\n", 0), 0u);
  // Issue #5: the frames carry the supports; the report lists them and the generated contacts
  // (§2.4: the right foot leaves the floor at 1/2, its heel touches it at 1).
  EXPECT_NE(frames.find("\"supports\":[\"left_ankle:sole\",\"right_ankle:toe\"]"),
            std::string::npos);
  const std::string report = slurp(out / "walk.report.txt");
  EXPECT_NE(report.find("1/2         walker  contact    right_ankle:toe leaves floor"),
            std::string::npos);
  EXPECT_NE(report.find("1           walker  contact    right_ankle:heel touches floor"),
            std::string::npos);
  EXPECT_NE(report.find("supports: right_ankle:sole"), std::string::npos);
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(RunCommand, NoTraceAndNoRecordUnlessAskedAndTheOtherOutputsTheSame) {
  const fs::path plain = fresh_dir("no_trace"), traced = fresh_dir("with_trace");
  ASSERT_EQ(run("run " + kWalk + " --out " + plain.string()), 0);
  ASSERT_EQ(run("run " + kWalk + " --out " + traced.string() + " --trace " +
                (traced / "walk.trace.json").string() + " --record " +
                (traced / "walk.lsr").string()),
            0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(plain)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"walk.bvh", "walk.frames.jsonl", "walk.report.txt"}));
  for (const auto& n : names) EXPECT_EQ(slurp(plain / n), slurp(traced / n)) << n;
}

// What a run's output says of its thread count: the trace's metadata and the record's header
// name the `--threads` given (docs/record.md), so those are masked; the rest must not differ.
std::string without_thread_count(const std::string& file, std::string bytes) {
  if (file.ends_with(".trace.json")) {
    const std::size_t at = bytes.find("\"threads\":");
    if (at != std::string::npos) {
      const std::size_t end = bytes.find_first_not_of("0123456789", at + 10);
      bytes.replace(at, end - at, "\"threads\":N");
    }
  }
  if (file.ends_with(".lsr") && bytes.size() > 12) {
    // The magic and version (12 bytes), the header's varint length, the header: the messages
    // follow.
    std::size_t at = 12, length = 0;
    for (int shift = 0; at < bytes.size(); shift += 7) {
      const auto b = static_cast<unsigned char>(bytes[at++]);
      length |= static_cast<std::size_t>(b & 0x7f) << shift;
      if (b < 0x80) break;
    }
    bytes.erase(0, std::min(bytes.size(), at + length));
  }
  return bytes;
}

TEST(RunCommand, ByteIdenticalForOneTwoAndFourThreadsAndReruns) {
  std::string golden[5];
  for (int rerun = 0; rerun < 2; ++rerun) {
    for (int threads : {1, 2, 4}) {
      const fs::path out = fresh_dir("threads" + std::to_string(threads));
      ASSERT_EQ(
          run("run " + kWalk + " --threads " + std::to_string(threads) + " --out " + out.string() +
              " --trace " + (out / "walk.trace.json").string() + " --record " +
              (out / "walk.lsr").string()),
          0);
      int k = 0;
      for (const char* f :
           {"walk.frames.jsonl", "walk.bvh", "walk.report.txt", "walk.trace.json", "walk.lsr"}) {
        const std::string bytes = without_thread_count(f, slurp(out / f));
        EXPECT_GT(bytes.size(), 1000u) << f;
        if (golden[k].empty()) golden[k] = bytes;
        // Not EXPECT_EQ: gtest's diff of two traces of 20 MB takes minutes.
        EXPECT_TRUE(bytes == golden[k]) << f << " with " << threads << " threads";
        ++k;
      }
    }
  }
}

TEST(RunCommand, TheTracesFlowsPairEverySendWithItsRecordedReceipt) {
  const fs::path out = fresh_dir("flows");
  ASSERT_EQ(run("run " + kWalk + " --out " + out.string() + " --trace " +
                (out / "walk.trace.json").string()),
            0);
  const auto trace = nlohmann::json::parse(slurp(out / "walk.trace.json"));
  std::map<int, std::string> thread_name;         // tid -> actor
  std::map<std::uint64_t, std::string> sent_to;   // message -> receiver "figure/actor"
  std::map<std::uint64_t, int> handled_on;        // message -> tid of its receipt slice
  std::map<std::uint64_t, int> starts, finishes;  // message -> tid of the flow's ends
  std::map<std::string, std::uint64_t> taken;     // receiver -> receipts seen so far
  for (const auto& e : trace["traceEvents"]) {
    const std::string ph = e["ph"].get<std::string>();
    const int tid = e["tid"].get<int>();
    if (ph == "M" && e["name"] == "thread_name") thread_name[tid] = e["args"]["name"];
    if (ph == "X" && e["args"]["phase"] == "sent") {
      const auto m = e["args"]["message"].get<std::uint64_t>();
      EXPECT_TRUE(sent_to.emplace(m, e["args"]["to"].get<std::string>()).second);
    }
    if (ph == "X" && e["args"]["phase"] == "handled") {
      const auto m = e["args"]["message"].get<std::uint64_t>();
      ASSERT_TRUE(sent_to.count(m)) << "a receipt before its send: " << m;
      EXPECT_TRUE(handled_on.emplace(m, tid).second) << "two receipts of " << m;
      // On the receiver's track, in the receiver's logical order.
      const auto to = e["args"]["to"].get<std::string>();
      EXPECT_EQ(to, sent_to[m]);
      EXPECT_EQ(to.substr(to.find('/') + 1), thread_name[tid]);
      EXPECT_EQ(e["args"]["receipt_order"].get<std::uint64_t>(), ++taken[to]) << m;
    }
    if (ph == "s") {
      EXPECT_TRUE(starts.emplace(e["id"].get<std::uint64_t>(), tid).second);
    }
    if (ph == "f") {
      EXPECT_TRUE(finishes.emplace(e["id"].get<std::uint64_t>(), tid).second);
    }
  }
  ASSERT_GT(sent_to.size(), 500u);
  // Every message of the walk was taken: one receipt, one arrow from the send to it.
  EXPECT_EQ(handled_on.size(), sent_to.size());
  EXPECT_EQ(starts.size(), sent_to.size());
  EXPECT_EQ(finishes.size(), sent_to.size());
  for (const auto& [m, tid] : handled_on) {
    ASSERT_TRUE(finishes.count(m)) << m;
    EXPECT_EQ(finishes[m], tid) << m;
    ASSERT_TRUE(starts.count(m)) << m;
    EXPECT_NE(starts[m], tid) << "an arrow from a send to its receipt crosses tracks: " << m;
  }
}

TEST(RunCommand, AnInvalidScoreExitsOneAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  {
    std::ofstream bad(dir / "bad.score");
    bad << "figure x {\n  stream left wrist {\n    direction 0 place low place proximal left "
           "shoulder position\n  }\n}\n";
  }
  const fs::path out = dir / "out";
  EXPECT_EQ(run("run " + (dir / "bad.score").string() + " --out " + out.string()), 1);
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, AnUnwritableOutputFailsAtOnceAndLeavesNoOutputAtAll) {
  const fs::path out = fresh_dir("unwritable");
  const fs::path report = fresh_dir("unwritable_report") / "r.txt";
  fs::create_directories(report.parent_path());
  // The frames' folder does not exist: nothing is simulated, nothing is written, and the
  // output folder this run would have created is not left behind.
  EXPECT_EQ(run("run " + kWalk + " --out " + out.string() + " --report " + report.string() +
                " --frames " + (out / "missing" / "f.jsonl").string() + " --progress never"),
            2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(report.parent_path()));  // no report, no temporary
}

TEST(RunCommand, ALimitIsReportedWithTimeJointSegmentAndWhatWasNotDone) {
  // The right wrist's last direction sign of the example asks for more than the arm reaches.
  const fs::path out = fresh_dir("limits");
  ASSERT_EQ(run("run " + std::string(LABANSIM_SOURCE_DIR) + "/examples/direction_signs.score" +
                " --out " + out.string()),
            0);
  const std::string report = slurp(out / "direction_signs.report.txt");
  EXPECT_NE(report.find("mover  limit      right_wrist: out of reach at right_wrist "
                        "(right_forearm), "),
            std::string::npos);
  EXPECT_NE(report.find(" not done, in direction 4\n"), std::string::npos);
  EXPECT_EQ(report.find("note: limit"), std::string::npos);
}

TEST(RunCommand, BadOptionsExitTwo) {
  EXPECT_EQ(run("run " + kWalk + " --policy nonsense --out " + fresh_dir("opt").string()), 2);
  EXPECT_EQ(run("run " + kWalk + " --threads 0 --out " + fresh_dir("opt").string()), 2);
  EXPECT_EQ(run("run " + kWalk + " --shape-paths bezier --out " + fresh_dir("opt").string()), 2);
  EXPECT_EQ(run("run /nonexistent.score --out " + fresh_dir("opt").string()), 2);
  EXPECT_EQ(run("body --body /nonexistent.json"), 2);
  EXPECT_EQ(run("body --height 0"), 2);
}

TEST(RunCommand, EveryCommandHasHelp) {
  for (const char* c : {"--help", "body --help", "run --help", "check --help", "fmt --help"}) {
    EXPECT_EQ(run(c), 0) << c;
  }
}

}  // namespace
