// Hello bullet: the camera in a game on Bullet. The level is a btCollisionWorld (a ground
// plane, a wall and a pillar); the player's own capsule is in the world too, in a group the
// queries' mask leaves out. A player walks along the wall and then round the pillar at 4 m/s; every
// frame one call answers all the queries the camera published. Prints CSV: time, the camera's
// position, the ray's hit (-1: none), the sphere's contacts and the queries answered.
#include <algorithm>
#include <btBulletCollisionCommon.h>
#include <cmath>
#include <cstdio>

#include <gamecam/bullet/camera_queries.h>
#include <gamecam/game_camera.h>

int main() {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &configuration);

  // The level: static objects in Bullet's default groups.
  btStaticPlaneShape groundShape(btVector3(0, 1, 0), 0);  // y = 0
  btBoxShape wallShape(btVector3(10, 2, 0.25f));          // half extents, m
  btCylinderShape pillarShape(btVector3(0.5f, 2, 0.5f));
  btCollisionObject ground, wall, pillar;
  ground.setCollisionShape(&groundShape);
  wall.setCollisionShape(&wallShape);
  wall.getWorldTransform().setOrigin(btVector3(2, 2, 2));  // x in [-8, 12], z in [1.75, 2.25]
  pillar.setCollisionShape(&pillarShape);
  pillar.getWorldTransform().setOrigin(btVector3(12, 2, -10.0f / 3.0f));
  for (btCollisionObject* o : {&ground, &wall, &pillar}) {
    world.addCollisionObject(o, btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
  // The player's capsule, in the character group: the camera's queries must not see it.
  btCapsuleShape playerShape(0.35f, 1.1f);
  btCollisionObject player;
  player.setCollisionShape(&playerShape);
  world.addCollisionObject(&player, btBroadphaseProxy::CharacterFilter,
                           btBroadphaseProxy::AllFilter);

  gamecam::GameCamera camera;  // third person
  camera.initialize(16.0f / 9.0f, 50.0f);
  // every kind of query: the thesis's ray and sphere, and the smart strategy's sweeps and probes
  camera.setAvoidance(gamecam::Avoidance::Smart | gamecam::Avoidance::Ray |
                      gamecam::Avoidance::Sphere);
  gamecam::bullet::QueryFilter filter;
  filter.mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::CharacterFilter;
  gamecam::bullet::CameraQueries queries(world, filter);

  const float dt = 1.0f / 60.0f;
  Eigen::Vector3f feet(-8, 0, 0);
  std::printf("time,cam_x,cam_y,cam_z,ray_hit,sphere_contacts,sweeps,probes\n");
  for (int frame = 0; frame < 60 * 10; ++frame) {
    // Along the wall to x = 12, then right, round the pillar (a circle of 3.3 m radius).
    const float t = frame * dt;
    const float a = std::max(0.0f, t - 5.0f) * 1.2f;  // rad turned
    const Eigen::Vector3f forward(std::cos(a), 0, -std::sin(a));
    feet += forward * 4.0f * dt;
    player.getWorldTransform().setOrigin(btVector3(feet.x(), feet.y() + 0.9f, feet.z()));
    world.updateSingleAabb(&player);

    camera.update(dt, feet + Eigen::Vector3f(0, 1.2f, 0), forward, gamecam::PadInput{});
    const gamecam::bullet::QueryReport report = queries.answer(camera);  // every query, one call
    // draw(camera.viewMatrix(), camera.projectionMatrix());

    if (frame % 30 == 0) {
      const Eigen::Vector3f p = camera.pose().position;
      std::printf("%.2f,%.3f,%.3f,%.3f,%.3f,%d,%d,%d\n", t, p.x(), p.y(), p.z(), report.rayHit,
                  report.sphereContacts, report.sweepsTested, report.probesTested);
    }
  }
  return 0;
}
