// The demo game's frame composition: HUD lines and the director's view of the rig.
#include "frame_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ground_height.h"
#include "segment.h"
#include "view_distances.h"

namespace gamecam::game {

namespace {

const char* modeLabel(CamMode m) {
  switch (m) {
    case CamMode::FirstPerson:
      return "first person";
    case CamMode::ThirdPerson:
      return "third person";
    case CamMode::Isometric:
      return "isometric";
  }
  return "?";
}

Eigen::Vector3f headingForward(float yawDeg) {
  const float h = yawDeg * 3.14159265f / 180.0f;
  return {std::cos(h), 0.0f, std::sin(h)};
}

}  // namespace

render::HudLine shotLine(const FrameState& s) {
  if (!s.shotJudged) {
    return {"first person: shot not judged", Eigen::Vector4f(0.75f, 0.8f, 0.85f, 1)};
  }
  char text[128];
  if (s.shotFaults == kShotGood) {
    std::snprintf(text, sizeof(text), "good shot  seen %3.0f %%  height %3.0f %%",
                  100.0f * s.seenFraction, 100.0f * std::min(s.screenHeight, 9.99f));
    return {text, Eigen::Vector4f(0.35f, 0.95f, 0.4f, 1)};
  }
  const char* why = (s.shotFaults & kShotInside) ? "camera inside player"
                    : (s.shotFaults & kShotUnseen) && (s.shotFaults & kShotClose)
                        ? "player unseen, too close"
                    : (s.shotFaults & kShotUnseen) ? "player unseen"
                                                   : "player too close";
  std::snprintf(text, sizeof(text), "BAD SHOT: %s  seen %3.0f %%  height %3.0f %%", why,
                100.0f * s.seenFraction, 100.0f * std::min(s.screenHeight, 9.99f));
  return {text, Eigen::Vector4f(1, 0.25f, 0.15f, 1)};
}

FrameComposer::FrameComposer(const render::SceneData& scene, const FrameComposerOptions& options)
    : options_(options) {
  environment_.ground.height = groundHeightUnder(scene);  // under the level's own floors
  // fog and ground reach as far as the level does (viewDistancesFor)
  const ViewDistances distances = viewDistancesFor(scene);
  environment_.fog.start = distances.fogStart;
  environment_.fog.end = distances.fogEnd;
  environment_.ground.radius = distances.groundRadius;
  directorFarPlane_ = distances.directorFarPlane;
  trailLength_ = std::max<std::size_t>(2, std::size_t(options.trailSeconds * options.frameRate));
}

void FrameComposer::record(const FrameState& s) {
  trail_.push_back(s.camera->pose().position);
  while (trail_.size() > trailLength_) trail_.pop_front();
}

render::Frame FrameComposer::compose(const FrameState& s) const {
  const GameCamera& cam = *s.camera;
  render::Frame f;
  f.environment = environment_;
  f.main.view = cam.viewMatrix();
  f.main.projection = cam.projectionMatrix();
  f.player.feetPosition = s.playerFeet;
  f.player.yawDeg = s.playerYaw;
  f.player.radius = s.playerRadius;
  f.player.height = s.playerHeight;
  // Hidden from the main view in first person, and whenever the camera is pushed into the
  // player (e.g. backed against a wall): the picture would show the capsule's inside only.
  const bool firstPerson = cam.mode() == CamMode::FirstPerson;
  const bool pushedIn =
      !firstPerson && eyeInsidePlayer(cam.pose().position, s.nearRadius, s.playerFeet,
                                      s.playerRadius, s.playerHeight);
  f.player.inMainView = !firstPerson && !pushedIn;
  if (!options_.overlay) return f;

  // HUD: time, mode, avoidance, TPC angle and distance, camera-player distance and
  // penetration, the shot's judgement; small enough to leave the picture readable (font
  // scale 1 at 360p, 2 at 720p, 3 at 1080p). Without the details: the flag first, then
  // the penetration, for tiles too small to carry more.
  f.hud.scale = options_.hudScale > 0 ? options_.hudScale : std::max(1, options_.height / 320);
  char line[128];
  const Eigen::Vector4f white(1, 1, 1, 1), dim(0.75f, 0.8f, 0.85f, 1);
  const render::HudLine flag = shotLine(s);
  const Eigen::Vector4f penetrationColor =
      s.penetration > 0.01f ? Eigen::Vector4f(1, 0.55f, 0.1f, 1) : dim;
  if (options_.hudDetails) {
    std::snprintf(line, sizeof(line), "t %6.2f s   %s", s.time, modeLabel(cam.mode()));
    f.hud.lines.push_back({line, white});
    std::snprintf(line, sizeof(line), "avoidance %s", s.avoidance.c_str());
    f.hud.lines.push_back({line, white});
    std::snprintf(line, sizeof(line), "tpc angle %5.1f deg  distance %5.1f m", cam.tpcAngle(),
                  cam.tpcDistance());
    f.hud.lines.push_back({line, dim});
    const float distance = (cam.pose().position - s.focus).norm();
    std::snprintf(line, sizeof(line), "camera-player %5.2f m  penetration %4.2f m", distance,
                  s.penetration);
    f.hud.lines.push_back({line, penetrationColor});
    f.hud.lines.push_back(flag);
  } else {
    f.hud.lines.push_back(flag);
    std::snprintf(line, sizeof(line), "penetration %4.2f m", s.penetration);
    f.hud.lines.push_back({line, penetrationColor});
  }

  // Director's view: above and behind the rig, framing the player and the camera.
  render::DirectorView& d = f.director;
  d.enabled = true;
  const int every = std::max(1, options_.directorEvery);
  d.redraw = s.frame % keyframeInterval(options_.frameRate) % every == 0;
  d.title = "director";
  const render::PixelRect vp = render::directorViewport(d, options_.width, options_.height);
  const Eigen::Vector3f camPos = cam.pose().position;
  // frame the player and the camera, but not farther than 20 m: an isometric camera
  // 60 m away leaves the frame rather than shrinking the player to a dot
  const float span = std::clamp((camPos - s.focus).norm(), 6.0f, 20.0f);
  const Eigen::Vector3f toCam = camPos - s.focus;
  const Eigen::Vector3f mid = s.focus + 0.5f * toCam * (span / std::max(span, toCam.norm()));
  const Eigen::Vector3f back = -headingForward(cam.pose().yawDeg);
  const Eigen::Vector3f side(-back.z(), 0.0f, back.x());
  const Eigen::Vector3f eye =
      mid + (0.55f * back + 0.8f * Eigen::Vector3f::UnitY() + 0.45f * side).normalized() *
                (1.6f * span + 6.0f);
  d.view.view = render::lookAt(eye, mid);
  d.view.projection =
      render::perspective(50.0f, float(vp.width) / float(vp.height), 0.2f, directorFarPlane_);

  render::DebugPrimitives& dbg = d.debug;
  // the trail: the camera's last seconds, fading out
  if (trail_.size() >= 2) {
    render::DebugPolyline trail;
    const std::size_t n = trail_.size();
    for (std::size_t i = 0; i < n; ++i) {
      trail.points.push_back(trail_[i]);
      const float a = 0.15f + 0.85f * float(i) / float(n - 1);
      trail.colors.push_back(Eigen::Vector4f(1.0f, 0.85f, 0.2f, a));
    }
    dbg.lines.push_back(std::move(trail));
  }
  // the ray and its hit point
  const Ray ray = cam.intersectionRay();
  if (ray.maxT > 0.0f) {
    render::DebugPolyline r;
    r.points = {ray.position, ray.position + ray.direction * ray.maxT};
    r.color =
        s.rayHit > 0 ? Eigen::Vector4f(1.0f, 0.3f, 0.25f, 1) : Eigen::Vector4f(0.3f, 1, 0.4f, 1);
    dbg.lines.push_back(r);
    if (s.rayHit > 0) {
      render::DebugBox hit;
      hit.center = ray.position + ray.direction * s.rayHit;
      hit.halfExtents = Eigen::Vector3f::Constant(0.12f);
      hit.color = Eigen::Vector4f(1.0f, 0.2f, 0.2f, 1);
      dbg.boxes.push_back(hit);
    }
  }
  // the bounding sphere, the current camera (frustum) and the desired camera (box)
  const BoundingSphere sphere = cam.boundingSphere();
  dbg.spheres.push_back({sphere.center, sphere.radius, Eigen::Vector4f(0.3f, 0.9f, 1.0f, 1)});
  render::DebugFrustum frustum;
  frustum.view = cam.viewMatrix();
  frustum.aspect = float(options_.width) / float(options_.height);
  frustum.length = std::max(0.8f, 0.12f * span);
  frustum.color = Eigen::Vector4f(1, 1, 1, 1);
  dbg.frustums.push_back(frustum);
  render::DebugBox desired;
  desired.center = cam.desiredPose().position;
  desired.halfExtents = Eigen::Vector3f::Constant(0.2f);
  desired.color = Eigen::Vector4f(0.2f, 1.0f, 0.3f, 1);
  desired.solid = false;
  dbg.boxes.push_back(desired);
  return f;
}

}  // namespace gamecam::game
