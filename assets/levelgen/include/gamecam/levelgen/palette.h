// Palette: the levels' materials, each named after what it is and given its own readable
// colour (MTL Kd, linear RGB in [0, 1]); see assets/README.md for the list.
#pragma once

#include <string>

#include <gamecam/levelgen/level_builder.h>

namespace gamecam::game {

/// Declares a level's materials on first use, so the MTL file lists only those it uses, in
/// the order they were first used.
class Palette {
 public:
  explicit Palette(LevelBuilder& builder) : builder_(builder) {}
  /// The material index of `name` in the builder; throws std::logic_error for a name without
  /// a colour.
  int operator()(const std::string& name);

 private:
  LevelBuilder& builder_;
};

}  // namespace gamecam::game
