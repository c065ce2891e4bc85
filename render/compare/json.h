// Private: the little JSON the comparator needs: escaping for writing, and a strict parser
// (RFC 8259 values; no comments) for reading its own failure files back into the report.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace gamecam::render::json {

/// A parsed JSON value.
struct Value {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> array;
  std::map<std::string, Value> object;

  /// The member `key` of an object, or a Null value when absent or not an object.
  const Value& operator[](const std::string& key) const;
  /// The string, or `fallback` when this is not a string.
  std::string str(const std::string& fallback = "") const;
  /// The number, or `fallback` when this is not a number.
  double num(double fallback = 0.0) const;
};

/// Parses a whole JSON text. Throws std::runtime_error "line L, column C: what".
Value parse(const std::string& text);

/// `text` as a JSON string literal, quotes included (", \, control characters escaped;
/// other UTF-8 bytes are passed through).
std::string quote(const std::string& text);

/// A number as JSON (finite; NaN and infinities become null), shortest round-trip form.
std::string number(double value);

}  // namespace gamecam::render::json
