// libFuzzer target for the record reader (docs/record.md "Fuzzing"): any bytes must read as a
// record or fail with a diagnostic naming the file and the byte, never crash; every message of
// a record that reads decodes or fails the same way, and what decodes prints as JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "actors/record_file.hpp"
#include "messages/codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace a = labansim::actors;
  auto opened = a::RecordReader::from_bytes(std::string(reinterpret_cast<const char*>(data), size),
                                            "fuzz.lsr");
  if (!opened) {
    if (opened.error().front().file != "fuzz.lsr") std::abort();
    (void)opened.error().render();
    return 0;
  }
  (void)a::header_json(opened.value()->header());
  a::RecordBlock block;
  for (;;) {
    auto more = opened.value()->next(block);
    if (!more) {
      if (more.error().front().path.rfind("byte ", 0) != 0) std::abort();
      return 0;
    }
    if (!more.value()) return 0;
    for (const auto& m : block.messages) {
      auto d = labansim::messages::decode(m.fields, m.type, nullptr, "fuzz.lsr",
                                          opened.value()->offset_of(m.fields));
      std::string json;
      if (d) labansim::messages::append_json(d.value(), json);
    }
  }
}
