// §4.1 program counters: a Figure 2.9 stream runs every instruction at its exact rational start.
#include "actors/program_counters.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "actors/engine.hpp"
#include "notation/score.hpp"

namespace labansim::actors {
namespace {

using messages::Rational;

messages::Program read_example(const std::string& name) {
  std::ifstream in(std::string(LABANSIM_SOURCE_DIR) + "/examples/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  auto r = notation::read_score(ss.str(), name);
  EXPECT_TRUE(r) << (r ? "" : r.error().render(ss.str()));
  return r.value();
}

TEST(ProgramCounters, Figure29StartsEveryInstructionAtItsExactTime) {
  const auto program = read_example("figure_2_9.score");
  const messages::Stream& stream = program.figures.at(0).streams.at(0).stream;
  ProgramCounters pc(stream);
  std::vector<std::pair<Rational, std::string>> starts;
  Rational t(0);
  for (int guard = 0; guard < 100 && !pc.dormant(); ++guard) {
    for (const auto* i : pc.fetch()) starts.emplace_back(t, messages::summary(*i));
    const auto d = pc.shortest_delay();
    if (!d) break;
    pc.advance(*d);
    t += *d;
  }
  const std::vector<std::pair<Rational, std::string>> expected = {
      {Rational(0), "null 10"},       {Rational(10), "direction 5"},
      {Rational(15), "direction 7"},  {Rational(22), "direction 3"},
      {Rational(22), "facing 6"},     {Rational(25), "direction 4"},
      {Rational(28), "revolution 3"}, {Rational(29), "direction 4"},
      {Rational(31), "null 2"},       {Rational(33), "null 5"},
      {Rational(38), "revolution 5"}, {Rational(38), "null 5"},
      {Rational(38), "shape 10"},     {Rational(43), "revolution 13"},
      {Rational(43), "direction 13"}, {Rational(48), "shape 8"},
      {Rational(56), "null 4"},
  };
  EXPECT_EQ(starts, expected);
  EXPECT_TRUE(pc.dormant());
  EXPECT_EQ(t, Rational(60));
}

TEST(ProgramCounters, EmptyStreamIsDormantAtOnce) {
  const messages::Stream empty;
  ProgramCounters pc(empty);
  EXPECT_TRUE(pc.dormant());
  EXPECT_TRUE(pc.fetch().empty());
  EXPECT_FALSE(pc.shortest_delay());
}

TEST(ProgramCounters, SmallerIntervalsThanDelaysKeepExactStarts) {
  const auto program = read_example("figure_2_9.score");
  ProgramCounters pc(program.figures.at(0).streams.at(0).stream);
  Rational t(0);
  std::vector<Rational> times;
  // Cycles of at most 1/3 unit: starts still land exactly.
  for (int guard = 0; guard < 1000 && !pc.dormant(); ++guard) {
    if (!pc.fetch().empty()) times.push_back(t);
    const auto d = pc.shortest_delay();
    if (!d) break;
    const Rational step = std::min(*d, Rational(1, 3));
    pc.advance(step);
    t += step;
  }
  const std::vector<Rational> expected = {Rational(0),  Rational(10), Rational(15), Rational(22),
                                          Rational(25), Rational(28), Rational(29), Rational(31),
                                          Rational(33), Rational(38), Rational(43), Rational(48),
                                          Rational(56)};
  EXPECT_EQ(times, expected);
}

/// The (time, summary) of every fetch until dormant.
std::vector<std::pair<Rational, std::string>> run_out(ProgramCounters pc) {
  std::vector<std::pair<Rational, std::string>> out;
  Rational t(0);
  for (int guard = 0; guard < 1000 && !pc.dormant(); ++guard) {
    for (const auto* i : pc.fetch()) out.emplace_back(t, messages::summary(*i));
    const auto d = pc.shortest_delay();
    if (!d) break;
    pc.advance(*d);
    t += *d;
  }
  return out;
}

TEST(ProgramCounters, AConcurrencyReadInPlaceRunsAsTheStreamOfItAlone) {
  // §6 a progression instruction's action: its counters read the concurrency itself.
  const auto program = read_example("figure_2_9.score");
  int concurrencies = 0;
  for (const auto& el : program.figures.at(0).streams.at(0).stream.elements) {
    const auto* c = std::get_if<messages::Concurrency>(&el);
    if (!c) continue;
    ++concurrencies;
    const messages::Stream alone{{*c}};
    const auto in_place = run_out(ProgramCounters(*c));
    EXPECT_FALSE(in_place.empty());
    EXPECT_EQ(in_place, run_out(ProgramCounters(alone)));
  }
  EXPECT_GE(concurrencies, 1);
  const messages::Concurrency empty;
  EXPECT_TRUE(ProgramCounters(empty).dormant());
}

}  // namespace
}  // namespace labansim::actors
