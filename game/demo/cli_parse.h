// Command-line parsing with gamecam's exit codes: help prints and gives 0, any usage error
// prints CLI11's message and gives 2 (interfaces.md: 2 = bad input), never CLI11's own codes.
#pragma once

#include <CLI/CLI.hpp>

namespace gamecam::game {

/// Parses argv into `app`. Returns -1 when the command should go on, else the exit code
/// (0 after --help, 2 after a usage error, its message already printed).
inline int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return -1;
}

}  // namespace gamecam::game

/// In a function returning int: parse or return the exit code.
#define GAMECAM_PARSE_OR_RETURN(app, argc, argv)                                       \
  if (const int gamecam_parse_rc = ::gamecam::game::parseCommandLine(app, argc, argv); \
      gamecam_parse_rc >= 0)                                                           \
  return gamecam_parse_rc
