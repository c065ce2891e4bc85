// Hello camera: the whole integration in one file. A player walks a square at
// 5 m/s; every frame the game updates the camera, answers its ray against the
// only geometry it has (a wall, the plane x = -4) and draws with its matrices. Prints
// the camera's trajectory as CSV: time, mode, player and camera positions.
#include <cmath>
#include <cstdio>

#include <gamecam/game_camera.h>

int main() {
  gamecam::GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(8.0f);

  const float dt = 1.0f / 60.0f;
  Eigen::Vector3f player(0, 1, 0);
  float yawDeg = 0.0f;
  std::printf("time,mode,player_x,player_y,player_z,cam_x,cam_y,cam_z,cam_yaw\n");
  for (int frame = 0; frame < 60 * 12; ++frame) {
    const float t = frame * dt;
    if (frame % 120 == 119) yawDeg += 90.0f;  // turn a corner every 2 s
    if (frame == 60 * 8) camera.setMode(gamecam::CamMode::Isometric);
    const float h = yawDeg * 3.14159265f / 180.0f;
    const Eigen::Vector3f forward(std::cos(h), 0.0f, std::sin(h));
    player += forward * 5.0f * dt;

    gamecam::PadInput pad;  // a real game fills this from its pad
    camera.update(dt, player, forward, pad);

    // The game's half of the interface: test the camera's ray against its world.
    const gamecam::Ray ray = camera.intersectionRay();
    if (ray.maxT > 0.0f && ray.direction.x() < 0.0f) {
      const float t = (-4.0f - ray.position.x()) / ray.direction.x();  // plane x = -4
      if (t > 0.0f && t < ray.maxT) camera.setRayCastParameter(t);
    }
    // draw(camera.viewMatrix(), camera.projectionMatrix());

    const gamecam::CameraPose pose = camera.pose();
    if (frame % 30 == 0) {
      std::printf("%.2f,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f\n", t,
                  static_cast<int>(camera.mode()), player.x(), player.y(), player.z(),
                  pose.position.x(), pose.position.y(), pose.position.z(), pose.yawDeg);
    }
  }
  return 0;
}
