// The git commit this program was built from (segments of different builds do not join).
#pragma once

namespace gamecam::game {

/// The source commit at build time: 40 hex digits, "-dirty" appended when tracked files had
/// changes, or "unknown" when the tree was no git checkout.
const char* buildCommit();

}  // namespace gamecam::game
