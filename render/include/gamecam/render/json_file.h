// JSON documents as gamecam reads and writes them (failure files, golden.json, summary.json,
// random_summary.json): nlohmann::ordered_json, whose objects keep the order members were
// written in; parse errors named FILE:LINE:COLUMN; numbers with a fixed count of decimals.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace gamecam::render {

/// A JSON document or value; objects keep their members in insertion order.
using Json = nlohmann::ordered_json;

/// A JSON text that does not parse: what() is "FILE:LINE:COLUMN: error: WHAT" (line and column
/// 1-based, the column in bytes), the position where the parser stopped.
class JsonError : public std::runtime_error {
 public:
  JsonError(const std::string& file, int line, int column, const std::string& problem);
  int line() const { return line_; }
  int column() const { return column_; }
  /// The problem alone, e.g. "syntax error while parsing object separator - ...".
  const std::string& problem() const { return problem_; }

 private:
  int line_, column_;
  std::string problem_;
};

/// A place in a text: 1-based line and 1-based column in bytes.
struct TextPosition {
  int line = 1;
  int column = 1;
};

/// The line and column of the byte at 0-based `offset` of `text` (an offset at or past the end
/// is the place just after the last byte). Lines end at '\n'.
TextPosition positionOf(const std::string& text, std::size_t offset);

/// Parses a whole JSON text (RFC 8259: no comments, no trailing commas, UTF-8); `file` names
/// it in the error. Throws JsonError.
Json parseJson(const std::string& text, const std::string& file);

/// Reads and parses the file `path`. Throws JsonError, or std::runtime_error naming the path
/// when it cannot be read.
Json readJsonFile(const std::string& path);

/// The document as the files hold it: two-space indent, members in order, a newline at the
/// end; bytes of strings that are not UTF-8 become U+FFFD.
std::string jsonText(const Json& document);

/// `value` rounded to `decimals` digits after the point (printf's rounding), as a JSON number:
/// an integer for decimals <= 0, null when it is not finite (JSON has no NaN).
Json fixedDecimals(double value, int decimals);

/// The member `key` of `object`, or a null value when `object` is not an object or lacks it.
const Json& memberOf(const Json& object, const char* key);

}  // namespace gamecam::render
