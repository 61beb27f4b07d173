// The record as a user meets it (docs/record.md): for every example, `run --record` then
// `replay --out` gives the run's frames, BVH and report byte for byte, and `verify --threads
// 1 2 4 --runs 3 --against` the record passes; every joint processor and the progression
// processor of the walk and the hand clap replay alone; a perturbed record is caught at exactly
// the perturbed message; bad records and arguments get a message and exit 1 with no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "actors/record_file.hpp"
#include "messages/codec.hpp"
#include "tests/app/cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using labansim::test::fresh_dir;
using labansim::test::slurp;

struct Ran {
  int code = 0;
  std::string err;
};

// `labansim ARGS`, its exit code and its stderr (stdout into `out` when given).
Ran labansim(const std::string& args, const fs::path& dir, const std::string& out = "/dev/null") {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd =
      std::string(LABANSIM_BINARY) + " " + args + " >" + out + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

// Every example score: examples/*.score and the LED scores examples/led/*.lbn, as paths
// under examples/.
std::vector<std::string> examples() {
  std::vector<std::string> out;
  const fs::path root = fs::path(LABANSIM_SOURCE_DIR) / "examples";
  for (const auto& e : fs::directory_iterator(root))
    if (e.path().extension() == ".score") out.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(root / "led"))
    if (e.path().extension() == ".lbn") out.push_back("led/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string score(const std::string& name) {
  return std::string(LABANSIM_SOURCE_DIR) + "/examples/" + name + ".score";
}

// An example's test name: "walk", "led_two_figures".
std::string name_of(const std::string& example) {
  std::string n = fs::path(example).stem().string();
  if (example.rfind("led/", 0) == 0) n = "led_" + n;
  return n;
}

class EveryExample : public testing::TestWithParam<std::string> {};

TEST_P(EveryExample, ReplayGivesTheRunsOutputsAndVerifyPasses) {
  const std::string name = name_of(GetParam());
  const std::string example = std::string(LABANSIM_SOURCE_DIR) + "/examples/" + GetParam();
  const fs::path dir = fresh_dir("rec_" + name);
  fs::create_directories(dir);
  const std::string record = (dir / (name + ".lsr")).string();
  auto ran = labansim("run " + example + " --progress never --out " + (dir / "run").string() +
                          " --record " + record,
                      dir);
  ASSERT_EQ(ran.code, 0) << ran.err;
  ran = labansim("replay " + record + " --progress never --out " + (dir / "replay").string(), dir);
  ASSERT_EQ(ran.code, 0) << ran.err;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "run")) {
    const fs::path twin = dir / "replay" / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    EXPECT_TRUE(slurp(e.path()) == slurp(twin)) << e.path().filename();
    ++files;
  }
  EXPECT_GE(files, 3u);
  ran = labansim("verify " + example + " --threads 1 2 4 --runs 3 --against " + record, dir);
  EXPECT_EQ(ran.code, 0) << ran.err;
}

INSTANTIATE_TEST_SUITE_P(Record, EveryExample, testing::ValuesIn(examples()),
                         [](const auto& info) { return name_of(info.param); });

std::vector<std::string> actors() {
  std::vector<std::string> out{"progression"};
  for (int j = 0; j < labansim::body::kBodyJointCount; ++j)
    out.emplace_back(labansim::body::name(labansim::body::joint_at(j)));
  return out;
}

class OneActor : public testing::TestWithParam<std::string> {};

TEST_P(OneActor, RunsAloneFromItsInboxAsRecorded) {
  const fs::path dir = fresh_dir("actor_" + GetParam());
  fs::create_directories(dir);
  for (const char* name : {"walk", "hand_clap"}) {
    const std::string record = (dir / (std::string(name) + ".lsr")).string();
    auto ran = labansim(
        "run " + score(name) + " --progress never --out " + dir.string() + " --record " + record,
        dir);
    ASSERT_EQ(ran.code, 0) << ran.err;
    ran = labansim("replay " + record + " --actor " + GetParam(), dir);
    EXPECT_EQ(ran.code, 0) << name << ": " << ran.err;
    EXPECT_NE(ran.err.find("as recorded"), std::string::npos) << ran.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Record, OneActor, testing::ValuesIn(actors()),
                         [](const auto& info) { return info.param; });

// The walk's record, and where in it the first message from `from` to `to` of type `type` is.
struct Located {
  std::string bytes;
  std::size_t offset = 0;  // of its fields
  labansim::actors::RecordedMessage message;
};

Located locate(const std::string& path, labansim::messages::ActorId from,
               labansim::messages::ActorId to, std::uint8_t type, int skip) {
  Located out;
  out.bytes = slurp(path);
  auto reader = labansim::actors::RecordReader::from_bytes(out.bytes, path).value();
  labansim::actors::RecordBlock block;
  while (reader->next(block).value()) {
    for (const auto& m : block.messages) {
      if (m.from != from || m.to != to || m.type != type || m.fields.size() < 8) continue;
      if (skip-- > 0) continue;
      out.offset = reader->offset_of(m.fields);
      out.message = m;
      return out;
    }
  }
  ADD_FAILURE() << "no such message";
  return out;
}

// Flips the lowest bit of the first double of the message's fields (a vector's x).
void perturb(const Located& at, const std::string& path, std::size_t byte) {
  std::string bytes = at.bytes;
  bytes[at.offset + byte] = static_cast<char>(bytes[at.offset + byte] ^ 1);
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string place(const labansim::actors::RecordedMessage& m) {
  return "cycle " + std::to_string(m.conversation.cycle) + " (time " +
         labansim::messages::to_string(m.conversation.time) + ")";
}

// A fresh record of the walk in `dir`.
std::string walk_record(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string record = (dir / "walk.lsr").string();
  EXPECT_EQ(
      labansim("run " + score("walk") + " --out " + dir.string() + " --record " + record, dir).code,
      0);
  return record;
}

// The replay `ran` stopped at exactly the message `at` (`what`: its ends, type and field).
void caught_at(const Ran& ran, const Located& at, const std::string& what) {
  EXPECT_EQ(ran.code, 1);
  EXPECT_NE(ran.err.find(place(at.message) + ", step "), std::string::npos) << ran.err;
  EXPECT_NE(ran.err.find("position " + std::to_string(at.message.position) + ": " + what),
            std::string::npos)
      << ran.err;
}

const auto kLeftWrist =
    labansim::messages::processor_actor(labansim::body::JointName::left_wrist);

TEST(PerturbedRecord, ReplayStopsAtTheChangedReply) {
  const fs::path dir = fresh_dir("perturbed");
  const std::string record = walk_record(dir);
  // The 11th QueryReply from the monitor to the left wrist: its vector's x (first byte).
  const Located at = locate(record, labansim::messages::kMonitor, kLeftWrist,
                            labansim::messages::type_index("QueryReply"), 10);
  const std::string bad = (dir / "bad.lsr").string();
  perturb(at, bad, 0);
  const auto ran = labansim("replay " + bad + " --out " + (dir / "replay").string(), dir);
  caught_at(ran, at, "monitor -> left_wrist QueryReply: field vector");
  EXPECT_FALSE(fs::exists(dir / "replay")) << "no partial output";
}

TEST(PerturbedRecord, ReplayActorStopsAtTheChangedMutation) {
  const fs::path dir = fresh_dir("perturbed_actor");
  const std::string record = walk_record(dir);
  // The 10th Mutation the left wrist sends: the vector's x, after kind, joint and other.
  const Located at = locate(record, kLeftWrist, labansim::messages::kMonitor,
                            labansim::messages::type_index("Mutation"), 10);
  const std::string bad = (dir / "bad.lsr").string();
  perturb(at, bad, 3);
  caught_at(labansim("replay " + bad + " --actor left_wrist", dir), at,
            "left_wrist -> monitor Mutation: field vector");
}

// Runs `args`; expects exit 1, nothing on stdout and `message` on stderr.
void refused(const std::string& args, const fs::path& dir, const std::string& message) {
  const fs::path out = dir / "stdout.txt";
  const auto ran = labansim(args, dir, out.string());
  EXPECT_EQ(ran.code, 1) << args << ": " << ran.err;
  EXPECT_NE(ran.err.find(message), std::string::npos) << args << ": " << ran.err;
  EXPECT_EQ(slurp(out), "") << args;
}

TEST(BadRecord, EachIsRefusedWithWhatWasExpectedAndNoOutput) {
  const fs::path dir = fresh_dir("bad_records");
  const std::string record = walk_record(dir);
  const std::string bytes = slurp(record);
  const auto write = [&](const std::string& name, const std::string& b) {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << b;
    return p;
  };
  const std::string truncated = write("truncated.lsr", bytes.substr(0, bytes.size() / 2));
  refused("record print " + truncated, dir, "truncated.lsr: error: truncated record");
  refused("replay " + truncated + " --out " + (dir / "t").string(), dir, "truncated record");
  EXPECT_FALSE(fs::exists(dir / "t"));
  std::string other = bytes;
  other[8] = 2;
  refused("record print " + write("v2.lsr", other), dir,
          "a record of another format version at byte 8 (expected version 1, found version 2)");
  refused("record print " + score("walk"), dir, "not a labansim record");
  refused("verify " + score("hand_clap") + " --against " + record, dir,
          "the score's hash does not match the record's");
  refused("record print " + record + " --actor left_elbw", dir, "unknown actor");
  refused("replay " + record + " --actor nobody", dir, "unknown actor");
  refused("record print " + record + " --cycle 100000..100010", dir, "cycle range outside the run");
  refused("record print " + record + " --type Move", dir, "unknown message type");
}

TEST(RecordPrint, JsonLinesFilteredByActorCycleAndType) {
  const fs::path dir = fresh_dir("record_print");
  const std::string record = walk_record(dir);
  const fs::path out = dir / "print.jsonl";
  ASSERT_EQ(labansim("record print " + record + " --actor left_wrist --cycle 3..4 --type Mutation",
                     dir, out.string())
                .code,
            0);
  std::istringstream lines(slurp(out));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("{\"header\":{\"labansim_version\":", 0), 0u) << line;
  std::size_t n = 0;
  for (; std::getline(lines, line); ++n) {
    EXPECT_NE(line.find("\"to\":\"monitor\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"from\":\"left_wrist\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"type\":\"Mutation\""), std::string::npos) << line;
    EXPECT_TRUE(line.find("\"cycle\":3,") != std::string::npos ||
                line.find("\"cycle\":4,") != std::string::npos)
        << line;
    EXPECT_NE(line.find("\"fields\":{\"primitive\":\"MOVE\",\"joint\":\"left_wrist\""),
              std::string::npos)
        << line;
  }
  EXPECT_EQ(n, 2u);  // one MOVE a cycle
}

// Golden records (after Box2D's determinism hash): the hash of the messages of the walk's and
// the hand clap's records. A change of behaviour shows here as a changed line; when it is
// meant, the new values come from
//   build/labansim run examples/walk.score --record /tmp/walk.lsr && build/labansim record hash
//   /tmp/walk.lsr build/labansim run examples/hand_clap.score --record /tmp/clap.lsr &&
//   build/labansim record hash /tmp/clap.lsr
TEST(GoldenRecord, TheWalkAndTheHandClap) {
  const fs::path dir = fresh_dir("golden");
  fs::create_directories(dir);
  for (const auto& [name, golden] :
       {std::pair<std::string, std::string>{"walk", "7c47471a1e6c249b"}, {"hand_clap", "59fae752c925e393"}}) {
    const std::string record = (dir / (name + ".lsr")).string();
    ASSERT_EQ(
        labansim("run " + score(name) + " --out " + dir.string() + " --record " + record, dir).code,
        0);
    const fs::path out = dir / "hash.txt";
    ASSERT_EQ(labansim("record hash " + record, dir, out.string()).code, 0);
    EXPECT_EQ(slurp(out), golden + "\n") << name;
  }
}

}  // namespace
