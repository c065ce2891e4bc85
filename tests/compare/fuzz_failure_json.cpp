// fuzz_failure_json: libFuzzer over the JSON parser that reads failure files back for the
// report. Any input must parse or throw std::runtime_error; what parses must survive quoting.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gamecam::render;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const json::Value v = json::parse(text);
    if (v.type == json::Value::Type::String &&
        json::parse(json::quote(v.string)).string != v.string) {
      std::abort();
    }
  } catch (const std::runtime_error&) {
  }
  // Any bytes quoted as a string must read back unchanged.
  if (json::parse(json::quote(text)).string != text) std::abort();
  return 0;
}
