// ScriptError: the exception every malformed playthrough script raises, naming file:line:column.
#pragma once

#include <stdexcept>
#include <string>

namespace gamecam::game {

/// A playthrough script that cannot be used. what() reads
///   FILE:LINE:COLUMN: error: WHAT; expected WHAT
/// with 1-based line and column (errors about the whole file point at 1:1). Control
/// characters in the parts are shown as '?', so the message is always one printable line.
class ScriptError : public std::runtime_error {
 public:
  /// `problem` says what is wrong, `expected` what would be right.
  ScriptError(const std::string& file, int line, int column, const std::string& problem,
              const std::string& expected);

  /// The script file as given to LoadScript/ParseScript.
  const std::string& file() const { return file_; }
  /// 1-based line of the offending text.
  int line() const { return line_; }
  /// 1-based column of the offending text.
  int column() const { return column_; }
  /// What is wrong (the text between "error: " and "; expected").
  const std::string& problem() const { return problem_; }
  /// What would be right (the text after "; expected ").
  const std::string& expected() const { return expected_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string problem_;
  std::string expected_;
};

}  // namespace gamecam::game
