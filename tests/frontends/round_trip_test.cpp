// What the front ends compile reads back from its canonical text as the same program, and that
// text is a fixed point of the printer (docs/language.md "Canonical form").
#include <gtest/gtest.h>

#include "frontends_support.hpp"
#include "notation/printer.hpp"
#include "notation/score.hpp"

namespace labansim::frontends {
namespace {

void expect_round_trip(const std::filesystem::path& path) {
  const std::string text = fe_testing::file_text(path);
  auto reading = read_program(path.string(), text);
  ASSERT_TRUE(reading) << reading.error().render(text);
  const std::string printed = notation::print(reading.value().program);
  auto back = notation::read_score(printed, "printed.score");
  ASSERT_TRUE(back) << path << "\n" << back.error().render(printed);
  EXPECT_TRUE(back.value() == reading.value().program) << path;
  EXPECT_EQ(notation::print(back.value()), printed) << path;
}

TEST(FrontendsRoundTrip, OurLedScores) {
  for (const auto& n : fe_testing::files_in(fe_testing::led_examples(), ".lbn")) {
    expect_round_trip(fe_testing::led_examples() / n);
  }
}

TEST(FrontendsRoundTrip, TheGestureLibrary) {
  const auto files = fe_testing::files_in(fe_testing::shared_gestures(), ".json");
  if (files.empty()) GTEST_SKIP() << fe_testing::shared_gestures().string() << " is absent";
  for (const auto& n : files) expect_round_trip(fe_testing::shared_gestures() / n);
}

}  // namespace
}  // namespace labansim::frontends
