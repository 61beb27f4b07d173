// libFuzzer target for a reader of other notations (docs/frontends.md "Fuzzing"), built once per
// reader: LABANSIM_FUZZ_FILE is the file name the bytes are read as (its extension picks the
// reader: gesture_fuzzer "fuzz.json", led_fuzzer "fuzz.lbn"). Any bytes must read or
// fail with diagnostics that have a position, never crash; a program that reads must pass the
// validator and round-trip through the canonical printer (the score it prints reads back as
// the same program, and printing it again gives the same text).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "frontends/read_program.hpp"
#include "notation/printer.hpp"
#include "notation/score.hpp"
#include "notation/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace f = labansim::frontends;
  namespace n = labansim::notation;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = f::read_program(LABANSIM_FUZZ_FILE, text);
  if (!r) {
    // Every error of the input has its position; the validator's complaints about a compiled
    // program (an error of the front end itself) have none.
    for (const auto& d : r.error().items()) {
      if (d.position.line <= 0) std::abort();
    }
    (void)r.error().render(text);
    return 0;
  }
  (void)f::render_warnings(r.value().warnings, text);
  if (!n::validate(r.value().program).empty()) std::abort();
  const std::string printed = n::print(r.value().program);
  auto again = n::read_score(printed, "printed.score");
  if (!again || !(again.value() == r.value().program) || n::print(again.value()) != printed) {
    std::abort();  // the printed program does not read back as itself
  }
  return 0;
}
