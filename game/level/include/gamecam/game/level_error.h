// LevelError: the one exception type the level loader and collision world throw for bad assets.
#pragma once

#include <stdexcept>
#include <string>

namespace gamecam::game {

/// A level file (or scene data) that cannot be used. what() names the file, what is wrong
/// with it and what to do about it, e.g.
/// "assets/levels/x.obj: mesh 'crate' vertex 12 has a non-finite coordinate (nan); ...".
class LevelError : public std::runtime_error {
 public:
  explicit LevelError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gamecam::game
