// course: a small test level with every feature the player meets, and a scripted walk through it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include <gamecam/game/player_input.h>

#include "box_world.h"

namespace gamecam::game::test {

/// Adds the course to `level`: a tiled 40 m floor with perimeter walls, a 0.25 m step, a 30 deg
/// ramp up to a plateau whose far edge is a 1.73 m ledge, stairs up to a 1.2 m platform with a
/// ledge, pillars and a 0.6 m low wall.
void buildCourse(BoxWorld& level);

/// Where the scripted walk starts: feet position (m) and yaw (deg).
Eigen::Vector3f courseStart();
float courseStartYaw();

/// One stretch of the scripted walk: `input` held for `seconds` (a multiple of 1/6 s, so 30, 60
/// and 144 Hz all change input at the same instants).
struct CourseSegment {
  float seconds;
  PlayerInput input;
};

/// About 17 s of walking, turning, strafing, jumping, stepping, climbing, falling off the ledge
/// and sliding along walls.
std::vector<CourseSegment> courseScript();

}  // namespace gamecam::game::test
