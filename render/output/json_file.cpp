// JSON parsing with FILE:LINE:COLUMN errors, the files' text layout and fixed-decimal numbers.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/json_file.h>

namespace gamecam::render {
namespace {

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line L, column C: WHAT"
// (its position counted its own way); the WHAT alone.
std::string problemOf(const nlohmann::json::parse_error& e) {
  const std::string what = e.what();
  const std::size_t at = what.find("parse error");
  const std::size_t colon = at == std::string::npos ? at : what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

}  // namespace

JsonError::JsonError(const std::string& file, int line, int column, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": error: " + problem),
      line_(line),
      column_(column),
      problem_(problem) {}

TextPosition positionOf(const std::string& text, std::size_t offset) {
  TextPosition p;
  const std::size_t end = offset < text.size() ? offset : text.size();
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

Json parseJson(const std::string& text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts the bytes read, the offending one included: it is at byte - 1.
    const TextPosition p = positionOf(text, e.byte > 0 ? e.byte - 1 : 0);
    throw JsonError(file, p.line, p.column, problemOf(e));
  } catch (const nlohmann::json::out_of_range& e) {
    // a number too large for a double (e.g. 999E9992): nlohmann gives no position
    const TextPosition p = positionOf(text, text.size());
    throw JsonError(file, p.line, p.column, e.what());
  }
}

Json readJsonFile(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readWholeFile(path);
  return parseJson(std::string(bytes.begin(), bytes.end()), path);
}

std::string jsonText(const Json& document) {
  return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Json fixedDecimals(double value, int decimals) {
  if (!std::isfinite(value)) return nullptr;
  if (decimals <= 0 && std::abs(value) < 9.0e18) {
    return static_cast<std::int64_t>(std::llround(value));
  }
  char text[400];  // the largest double has 309 digits before the point
  std::snprintf(text, sizeof text, "%.*f", decimals < 0 ? 0 : decimals > 17 ? 17 : decimals, value);
  // The double nearest the printed decimal: nlohmann writes it back with those digits (its
  // shortest round-trip form), trailing zeros dropped.
  return std::strtod(text, nullptr);
}

const Json& memberOf(const Json& object, const char* key) {
  static const Json kNull;
  if (!object.is_object()) return kNull;
  const auto it = object.find(key);
  return it == object.end() ? kNull : *it;
}

}  // namespace gamecam::render
