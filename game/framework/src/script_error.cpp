// ScriptError: formats FILE:LINE:COLUMN: error: WHAT; expected WHAT.
#include <gamecam/game/script_error.h>

namespace gamecam::game {
namespace {

/// The text with control characters (NUL, newlines, escapes) shown as '?', so what() is one
/// printable line whatever bytes the script or yaml-cpp's message held.
std::string OneLine(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = '?';
  }
  return s;
}

}  // namespace

ScriptError::ScriptError(const std::string& file, int line, int column, const std::string& problem,
                         const std::string& expected)
    : std::runtime_error(OneLine(file) + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": error: " + OneLine(problem) + "; expected " + OneLine(expected)),
      file_(file),
      line_(line),
      column_(column),
      problem_(OneLine(problem)),
      expected_(OneLine(expected)) {}

}  // namespace gamecam::game
