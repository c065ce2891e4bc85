// Golden-image regression checks of playthrough scripts: each script's
// screenshots compared with committed goldens (tolerance, diff images, an HTML
// report) and its simulation state hash compared with the committed one.
//
// Layout: tests/golden/<name>/golden.json + <shot>.png, where <name> is the
// script's path below scripts/ without .yaml (scripts/situations/a_ledge.yaml ->
// situations/a_ledge). golden.json records the renderer the goldens were made
// with (GL_RENDERER, GL_VERSION, backend, resolution) and the state hash. Goldens
// of another renderer live in tests/golden/<name>/alt/<renderer-slug>/. A script
// played under another avoidance strategy (`--avoidance ray`) is its own golden set,
// tests/golden/<name>@<strategy>/. Goldens are written only by `gamecam golden
// update`, never by a check.
#pragma once

#include <string>
#include <vector>

namespace gamecam::game {

struct GoldenOptions {
  std::vector<std::string> scripts;  ///< playthrough scripts
  std::string goldenRoot;            ///< tests/golden of the source tree
  std::string reportDir;             ///< failure artefacts + report.html (check only)
  std::string backend = "auto";      ///< GL backend
  bool alternate = false;            ///< update: write goldens for this renderer under alt/
  std::string avoidance;             ///< play under this strategy (golden set <name>@<it>);
                                     ///< empty: the script's own
  bool quiet = false;
};

/// The golden name of a script: its path below a `scripts` folder without the
/// extension, else its file name without the extension.
std::string goldenName(const std::string& scriptPath);
/// The golden set of a script played under `avoidance` (empty: the script's own):
/// goldenName(script), plus "@" + avoidance when given (situations/a_ledge@ray).
std::string goldenName(const std::string& scriptPath, const std::string& avoidance);

/// A renderer string as a folder name: "llvmpipe (LLVM 15.0.6, 256 bits)" ->
/// "llvmpipe_LLVM_15.0.6_256_bits".
std::string rendererSlug(const std::string& glRenderer);

/// Checks every script: 0 all match, 1 a shot or a state hash differs or a golden
/// is missing (the message gives the command that creates it), 2 bad input.
int goldenCheck(const GoldenOptions& options);
/// Re-renders every script and rewrites its goldens and golden.json. 0 or 2.
int goldenUpdate(const GoldenOptions& options);

/// `gamecam golden check|update ...` (argv[0] is "golden").
int goldenMain(int argc, char** argv, const std::string& defaultGoldenRoot);

}  // namespace gamecam::game
