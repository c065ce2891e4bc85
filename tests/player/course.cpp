// course: the layout of the player's test course and the input script that walks it.
#include "course.h"

#include <cmath>

namespace gamecam::game::test {
namespace {

PlayerInput input(float strafe, float forward, float turn = 0, float look = 0, bool jump = false) {
  PlayerInput in;
  in.move = Eigen::Vector2f(strafe, forward);
  in.turn = turn;
  in.look = look;
  in.jump = jump;
  return in;
}

}  // namespace

void buildCourse(BoxWorld& level) {
  level.addFloor(-20, -20, 20, 20, 0, 2);
  level.addBox({-21, 0, -21}, {21, 3, -20});  // perimeter
  level.addBox({-21, 0, 20}, {21, 3, 21});
  level.addBox({-21, 0, -20}, {-20, 3, 20});
  level.addBox({20, 0, -20}, {21, 3, 20});
  level.addBox({-14, 0, -3}, {-11, 0.25f, 3});  // a step up and down
  const float rampTop = 3 * std::tan(30 * 3.14159265f / 180);
  level.addRamp(-2, -3, 1, 3, 0, rampTop);         // 30 deg ramp ...
  level.addBox({1, 0, -3}, {4, rampTop, 3});       // ... to a plateau with a ledge at x = 4
  level.addStairs(9, 0, 6, 0.2f, 0.3f, 4);         // stairs ...
  level.addBox({10.8f, 0, -2}, {14, 1.2f, 2});     // ... up to a platform with a ledge at x = 14
  level.addBox({18.4f, 0, -9}, {19.2f, 3, -8});    // a pillar 0.8 m from the wall: a squeeze
  level.addBox({6, 0, -16}, {7, 3, -15});          // a pillar
  level.addBox({11, 0, -17}, {11.5f, 0.6f, -11});  // a low wall
}

Eigen::Vector3f courseStart() { return {-18, 0, 0}; }
float courseStartYaw() { return 0; }

std::vector<CourseSegment> courseScript() {
  return {
      {2.0f, input(0, 1)},               // over the step, up and down
      {0.5f, input(0, 1, 0, 0, true)},   // a running jump
      {2.0f, input(0, 1)},               // up the ramp onto the plateau
      {1.0f, input(0, 1)},               // off its ledge, fall, land
      {1.5f, input(0, 1)},               // up the stairs, across the platform, off its ledge
      {1.0f, input(0, 1)},               // into the perimeter wall
      {1.0f, input(0, 0, 1, 0.5f)},      // turn around on the spot, looking up
      {1.0f, input(0, 1, 0.5f, -0.5f)},  // arc right, looking down
      {3.0f, input(0.5f, 1)},            // diagonally into the wall, sliding along it past a pillar
      {1.0f, input(-1, 0, -0.5f)},       // strafe left while turning left
      {1.5f, input(0, 1)},               // into the low wall
      {0.5f, input(0, 0, 0, 0, true)},   // jump on the spot
      {1.0f, input(0, 0)},               // stand
  };
}

}  // namespace gamecam::game::test
