// "Nothing crashes on any input": every example score, mutated by a seeded generator (numbers
// replaced, words swapped for other words of the examples, lines dropped or doubled), either
// fails to read with diagnostics or runs through the whole network (monitor, joint processors,
// progression) to the end or to a clear error, with finite positions and constant bone lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "notation/score.hpp"
#include "tests/robustness/robustness_support.hpp"

namespace labansim {
namespace {

namespace fs = std::filesystem;
using testing::kExamples;
using testing::simulate;
using testing::slurp;

struct Token {
  std::size_t begin, length;
  bool number;
};

// Numbers (integers, decimals, rationals) and words of the score; the rest is left alone.
std::vector<Token> tokens(const std::string& text) {
  static const std::regex re(R"([0-9]+(?:\.[0-9]+)?(?:/[0-9]+)?|[A-Za-z_][A-Za-z_0-9]*)");
  std::vector<Token> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    const char c = it->str()[0];
    out.push_back({static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()),
                   c >= '0' && c <= '9'});
  }
  return out;
}

class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<std::string>& words) : rng_(seed), words_(words) {}

  std::string mutate(std::string text) {
    const int n = 1 + pick(3);
    for (int k = 0; k < n; ++k) text = once(text);
    return text;
  }

 private:
  std::string once(const std::string& text) {
    const int kind = pick(10);
    if (kind >= 8) return lines(text, kind == 8);
    const auto ts = tokens(text);
    std::vector<Token> pool;
    for (const auto& t : ts)
      if (t.number == (kind < 4)) pool.push_back(t);
    if (pool.empty()) return text;
    const Token t = pool[static_cast<std::size_t>(pick(static_cast<int>(pool.size())))];
    static const std::vector<std::string> numbers = {"0",   "1",      "2",  "1/7", "3/2", "100",
                                                     "0.5", "1/1000", "45", "-1",  "7/3", "0.0"};
    const std::string& by =
        kind < 4 ? numbers[static_cast<std::size_t>(pick(12))]
                 : words_[static_cast<std::size_t>(pick(static_cast<int>(words_.size())))];
    return text.substr(0, t.begin) + by + text.substr(t.begin + t.length);
  }

  // Drops (or doubles) one line.
  std::string lines(const std::string& text, bool drop) {
    std::vector<std::string> ls;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) ls.push_back(l);
    if (ls.empty()) return text;
    const auto i = static_cast<std::size_t>(pick(static_cast<int>(ls.size())));
    if (drop) {
      ls.erase(ls.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ls.insert(ls.begin() + static_cast<std::ptrdiff_t>(i), ls[i]);
    }
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  }

  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  std::mt19937_64 rng_;
  const std::vector<std::string>& words_;
};

struct Tally {
  int mutants = 0, unreadable = 0, too_long = 0, ran = 0, refused = 0, threaded = 0;
};

TEST(MutatedScores, ReadWithDiagnosticsOrSimulateSoundly) {
  std::vector<fs::path> scores;
  for (const auto& e : fs::directory_iterator(kExamples))
    if (e.path().extension() == ".score") scores.push_back(e.path());
  std::sort(scores.begin(), scores.end());
  ASSERT_GE(scores.size(), 20u);
  std::set<std::string> vocabulary;
  for (const auto& p : scores) {
    const std::string text = slurp(p);
    for (const auto& t : tokens(text))
      if (!t.number) vocabulary.insert(text.substr(t.begin, t.length));
  }
  const std::vector<std::string> words(vocabulary.begin(), vocabulary.end());
  // 12 per score in the suite; LABANSIM_MUTANTS_PER_SCORE=N for a longer search by hand.
  const char* per_score = std::getenv("LABANSIM_MUTANTS_PER_SCORE");
  const int kPerScore = per_score ? std::max(1, std::atoi(per_score)) : 12;
  Tally tally;
  for (std::size_t s = 0; s < scores.size(); ++s) {
    const std::string original = slurp(scores[s]);
    for (int k = 0; k < kPerScore; ++k) {
      Mutator m(
          1978u * 1000u + s * static_cast<std::uint64_t>(kPerScore) + static_cast<std::uint64_t>(k),
          words);
      const std::string text = m.mutate(original);
      const std::string what = scores[s].filename().string() + " mutant " + std::to_string(k);
      ++tally.mutants;
      auto program = notation::read_score(text, what);
      if (!program) {
        // Diagnostics name the file, a line and a column.
        EXPECT_NE(program.error().render(text).find(what + ":"), std::string::npos) << what;
        EXPECT_NE(program.error().render(text).find("expected"), std::string::npos)
            << program.error().render(text);
        ++tally.unreadable;
        continue;
      }
      // Keep the suite short: long scores and fine frame rates are not what is tested here.
      if (messages::score_end(program.value()) > messages::Rational(12)) {
        ++tally.too_long;
        continue;
      }
      auto r = simulate(program.value(), 1);
      if (!r) {
        EXPECT_FALSE(r.error().render("").empty()) << what;
        ++tally.refused;
        continue;
      }
      ++tally.ran;
      for (const auto& f : r.value().figures) {
        std::string first;
        EXPECT_EQ(testing::unsound_poses(f, &first), 0) << what << ": " << first;
      }
      // Odd input is no excuse for nondeterminism: every fourth mutant again on two threads.
      if (k % 4 == 0) {
        auto again = simulate(program.value(), 2);
        ASSERT_TRUE(again) << what;
        ASSERT_EQ(again.value().figures.size(), r.value().figures.size());
        for (std::size_t f = 0; f < r.value().figures.size(); ++f) {
          const auto& a = r.value().figures[f].poses;
          const auto& b = again.value().figures[f].poses;
          ASSERT_EQ(a.size(), b.size()) << what;
          for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_TRUE(a[i].joints == b[i].joints) << what << " frame " << i;
        }
        ++tally.threaded;
      }
    }
  }
  std::cerr << tally.mutants << " mutants: " << tally.unreadable << " unreadable, "
            << tally.too_long << " longer than 12 units, " << tally.refused << " refused, "
            << tally.ran << " simulated (" << tally.threaded << " also on two threads)\n";
  // The generator must reach the simulator, not only the parser.
  EXPECT_GE(tally.ran, tally.mutants / 5);
}

}  // namespace
}  // namespace labansim
