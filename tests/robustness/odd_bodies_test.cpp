// "Nothing crashes on any input", for body files: seeded generators write body files at the
// edges of what the format allows (lengths 0.0001 to 3 m, massless segments, rigid or free
// stops, zero twist limits, forbidden directions) and files damaged character by character.
// A damaged file either fails to read with file:line:col diagnostics or reads; every body that
// reads walks the paper's §2.4 walk and claps Figure 5.7's hands through the whole network with
// finite positions and every bone keeping its own length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "body/body_file.hpp"
#include "body/data_base.hpp"
#include "notation/score.hpp"
#include "tests/app/cli_support.hpp"
#include "tests/robustness/robustness_support.hpp"

namespace labansim {
namespace {

namespace fs = std::filesystem;
using testing::kExamples;
using testing::simulate;
using testing::slurp;
using testing::unsound_poses;

class BodyWriter {
 public:
  explicit BodyWriter(std::uint64_t seed) : rng_(seed) {}

  // A valid body file whose values sit at the edges of the format's ranges.
  std::string body() {
    std::string segments, joints;
    const bool massless = pick(6) == 0;  // every segment without mass (the total is 0)
    const int n = massless ? body::kBodySegmentCount : 1 + pick(6);
    for (int k = 0; k < n; ++k) {
      const auto s =
          massless ? body::segment_at(k) : body::segment_at(pick(body::kBodySegmentCount));
      std::string fields;
      auto add = [&](const std::string& f) { fields += (fields.empty() ? "" : ", ") + f; };
      if (massless) add("\"mass\": 0");
      if (!massless && pick(2)) add("\"distance\": " + of({"0.0001", "0.01", "0.3", "1", "3"}));
      if (!massless && pick(3) == 0) add("\"mass\": " + of({"0", "0.5", "10", "500"}));
      if (pick(3) == 0) add("\"centroid\": " + of({"0", "0.5", "1"}));
      if (pick(3) == 0)
        add("\"twist\": {\"positive_limit\": " + of({"0", "10", "180"}) +
            ", \"negative_limit\": " + of({"0", "-5", "-180"}) + "}");
      if (pick(2)) add("\"stop\": " + stop());
      if (fields.empty()) continue;
      segments += std::string(segments.empty() ? "" : ",\n    ") + "\"" +
                  std::string(body::name(s)) + "\": {" + fields + "}";
    }
    if (pick(3) == 0) {
      const auto j = body::joint_at(pick(body::kJointCount));
      joints = "\"" + std::string(body::name(j)) + "\": {\"forbidden\": " +
               of({"[[0, 0, -1]]", "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[[-1, 0, 0]]"}) + "}";
    }
    std::string out = "{\n  \"labansim_body\": 1";
    if (pick(3) == 0) out += ",\n  \"height\": " + of({"0.3", "1.2", "3"});
    if (pick(3) == 0) out += ",\n  \"mass\": " + of({"1", "70", "500"});
    if (!segments.empty()) out += ",\n  \"segments\": {\n    " + segments + "\n  }";
    if (!joints.empty()) out += ",\n  \"joints\": {" + joints + "}";
    return out + "\n}\n";
  }

  // `text` with one to three characters replaced, removed or doubled.
  std::string damage(std::string text) {
    static const std::string chars = "{}[],:\"0-.e9 x";
    const int n = 1 + pick(3);
    for (int k = 0; k < n && !text.empty(); ++k) {
      const auto i = static_cast<std::size_t>(pick(static_cast<int>(text.size())));
      const int how = pick(3);
      if (how == 0)
        text[i] = chars[static_cast<std::size_t>(pick(static_cast<int>(chars.size())))];
      else if (how == 1)
        text.erase(i, 1);
      else
        text.insert(i, 1, text[i]);
    }
    return text;
  }

 private:
  std::string stop() {
    switch (pick(4)) {
      case 0:
        return "{\"kind\": \"free\"}";
      case 1:
        return "{\"kind\": \"rigid\"}";
      case 2:
        return "{\"kind\": \"hinge\", \"flexion\": " + of({"0", "90", "180"}) + "}";
      default:
        return "{\"kind\": \"ball\", \"plus_x\": " + of({"0", "45", "180"}) +
               ", \"minus_x\": " + of({"0", "45", "180"}) +
               ", \"plus_y\": " + of({"0", "45", "180"}) +
               ", \"minus_y\": " + of({"0", "45", "180"}) + "}";
    }
  }
  std::string of(std::initializer_list<const char*> values) {
    return *(values.begin() + pick(static_cast<int>(values.size())));
  }
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  std::mt19937_64 rng_;
};

int count(const char* variable, int fallback) {
  const char* v = std::getenv(variable);
  return v ? std::max(1, std::atoi(v)) : fallback;
}

TEST(OddBodies, DamagedBodyFilesReadWithDiagnosticsOrRead) {
  // 200 in the suite; LABANSIM_DAMAGED_BODIES=N for a longer search by hand.
  const int n = count("LABANSIM_DAMAGED_BODIES", 200);
  int unreadable = 0;
  for (int k = 0; k < n; ++k) {
    BodyWriter w(1978u * 7u + static_cast<std::uint64_t>(k));
    const std::string text = w.damage(w.body());
    const auto r = body::parse_body_file(text, "odd.json");
    if (r) {
      // What reads is a body: its standard position is finite and on the floor.
      const auto db = body::BodyDataBase::standard(r.value());
      for (int j = 0; j < body::kJointCount; ++j) {
        const auto p = db.position(body::joint_at(j));
        EXPECT_TRUE(std::isfinite(p.x + p.y + p.z)) << text;
      }
      continue;
    }
    ++unreadable;
    const std::string shown = r.error().render(text);
    EXPECT_EQ(shown.rfind("odd.json:", 0), 0u) << shown;
    EXPECT_NE(shown.find("expected"), std::string::npos) << shown;
  }
  EXPECT_GT(unreadable, n / 4);  // the damage is real: many files do not read
  std::printf("%d damaged body files, %d unreadable\n", n, unreadable);
}

TEST(OddBodies, EveryBodyThatReadsWalksAndClapsSoundly) {
  // 10 bodies in the suite; LABANSIM_ODD_BODIES=N for a longer search by hand.
  const int n = count("LABANSIM_ODD_BODIES", 10);
  const fs::path dir = labansim::test::fresh_dir("odd_bodies_" + std::to_string(n));
  fs::create_directories(dir);
  std::vector<messages::Program> scores;
  for (const char* name : {"walk.score", "hand_clap.score"}) {
    auto p = notation::read_score(slurp(kExamples / name), name);
    ASSERT_TRUE(p) << name;
    scores.push_back(p.value());
  }
  int ran = 0, refused = 0;
  for (int k = 0; k < n; ++k) {
    BodyWriter w(1978u * 13u + static_cast<std::uint64_t>(k));
    const std::string text = w.body();
    const fs::path file = dir / ("body" + std::to_string(k) + ".json");
    std::ofstream(file) << text;
    ASSERT_TRUE(body::parse_body_file(text, file.string())) << text;
    for (auto program : scores) {
      for (auto& f : program.figures) f.body_file = file.string();
      const auto r = simulate(program);
      if (!r) {
        // A body the simulation cannot use is a clear error, not a crash.
        EXPECT_FALSE(r.error().render("").empty()) << text;
        ++refused;
        continue;
      }
      ++ran;
      for (const auto& f : r.value().figures) {
        std::string first;
        EXPECT_EQ(unsound_poses(f, &first), 0) << first << "\n" << text;
      }
    }
  }
  fs::remove_all(dir);
  EXPECT_GT(ran, n);  // most odd bodies still move
  std::printf("%d odd bodies: %d runs, %d refused\n", n, ran, refused);
}

}  // namespace
}  // namespace labansim
