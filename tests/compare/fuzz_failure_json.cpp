// fuzz_failure_json: libFuzzer over parseJson (json_file.h), which reads failure files back for
// the report. Any input must parse or throw JsonError with a position inside the text (or just
// after it); what parses must read back the same from its written text; any bytes written as a
// string must give a JSON text that parses, and valid UTF-8 must come back unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <gamecam/render/json_file.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gamecam::render;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Json v = parseJson(text, "fuzz.json");
    if (parseJson(jsonText(v), "again.json") != v) std::abort();
  } catch (const JsonError& e) {
    const TextPosition end = positionOf(text, text.size());
    if (e.line() < 1 || e.column() < 1 || e.line() > end.line) std::abort();
  }
  const Json back = parseJson(jsonText(Json(text)), "string.json");
  if (!back.is_string()) std::abort();
  bool utf8 = true;
  try {
    (void)Json(text).dump();  // strict: throws for bytes that are not UTF-8
  } catch (const Json::type_error&) {
    utf8 = false;
  }
  if (utf8 && back.get<std::string>() != text) std::abort();
  return 0;
}
