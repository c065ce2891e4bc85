// ScriptError: formats FILE:LINE:COLUMN: error: WHAT; expected WHAT.
#include <gamecam/game/script_error.h>

namespace gamecam::game {

ScriptError::ScriptError(const std::string& file, int line, int column, const std::string& problem,
                         const std::string& expected)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": error: " + problem + "; expected " + expected),
      file_(file),
      line_(line),
      column_(column),
      problem_(problem),
      expected_(expected) {}

}  // namespace gamecam::game
