// GameCamera: the public face of CameraCore (camera_core.h), which holds the state and runs
// the pipeline; this file converts between the API's float types and the core's doubles.
#include "gamecam/game_camera.h"

#include "camera_core.h"

namespace gamecam {

GameCamera::GameCamera(const CameraSettings& settings)
    : core_(std::make_unique<detail::CameraCore>(settings)) {}
GameCamera::~GameCamera() = default;
GameCamera::GameCamera(const GameCamera& other)
    : core_(std::make_unique<detail::CameraCore>(*other.core_)) {}
GameCamera& GameCamera::operator=(const GameCamera& other) {
  if (this != &other) *core_ = *other.core_;
  return *this;
}
GameCamera::GameCamera(GameCamera&& other) noexcept = default;
GameCamera& GameCamera::operator=(GameCamera&& other) noexcept = default;

void GameCamera::initialize(float aspectRatio, float fovYDeg) {
  core_->initialize(aspectRatio, fovYDeg);
}

void GameCamera::update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                        const Eigen::Vector3f& playerOrientation, const PadInput& pad) {
  core_->update(elapsedSeconds, playerPosition, playerOrientation, pad);
}

CamMode GameCamera::mode() const { return core_->mode(); }
void GameCamera::setMode(CamMode mode) { core_->setMode(mode); }
float GameCamera::tpcAngle() const { return static_cast<float>(core_->tpcAngle()); }
void GameCamera::setTpcAngle(float deg) { core_->setTpcAngle(deg); }
float GameCamera::tpcDistance() const { return static_cast<float>(core_->tpcDistance()); }
void GameCamera::setTpcDistance(float metres) { core_->setTpcDistance(metres); }
Eigen::Vector3f GameCamera::fpcOffset() const { return core_->fpcOffset().cast<float>(); }
void GameCamera::setFpcOffset(const Eigen::Vector3f& offset) { core_->setFpcOffset(offset); }
float GameCamera::icDistance() const { return static_cast<float>(core_->icDistance()); }
void GameCamera::setIcDistance(float metres) { core_->setIcDistance(metres); }
Eigen::Vector3f GameCamera::icLookDir() const { return core_->icLookDir().cast<float>(); }
void GameCamera::setIcLookDir(const Eigen::Vector3f& dir) { core_->setIcLookDir(dir); }
Avoidance GameCamera::avoidance() const { return core_->avoidance(); }
void GameCamera::setAvoidance(Avoidance strategies) { core_->setAvoidance(strategies); }

const Eigen::Matrix4f& GameCamera::viewMatrix() const { return core_->viewMatrix(); }
const Eigen::Matrix4f& GameCamera::projectionMatrix() const { return core_->projectionMatrix(); }

Ray GameCamera::intersectionRay() const {
  const detail::RayD& r = core_->ray();
  return Ray{r.position.cast<float>(), r.direction.cast<float>(), static_cast<float>(r.maxT)};
}
void GameCamera::setRayCastParameter(float t) { core_->reportRay(t); }

BoundingSphere GameCamera::boundingSphere() const {
  return BoundingSphere{core_->body().position.cast<float>(),
                        static_cast<float>(core_->sphereRadius())};
}
void GameCamera::setCollisionParameter(const Eigen::Vector3f& avgCollisionPoint,
                                       const Eigen::Vector3f& substepPosition) {
  core_->reportCollision(avgCollisionPoint, substepPosition);
}

SphereSweep GameCamera::sphereSweep(SweepKind which) const { return core_->sweep(which); }
void GameCamera::setSweepResult(SweepKind which, float contactDistance) {
  core_->reportSweep(which, contactDistance, Eigen::Vector3f::Zero());
}
void GameCamera::setSweepResult(SweepKind which, float contactDistance,
                                const Eigen::Vector3f& normal) {
  core_->reportSweep(which, contactDistance, normal);
}
float GameCamera::lineOfSightLimit() const { return static_cast<float>(core_->lineOfSightLimit()); }

int GameCamera::viewProbeCount() const { return core_->viewProbeCount(); }
const ViewProbe& GameCamera::viewProbe(int index) const { return core_->viewProbe(index); }
void GameCamera::setViewProbeResult(int index, float contactDistance,
                                    std::uint32_t blockedTargets) {
  core_->reportViewProbe(index, contactDistance, blockedTargets);
}
ViewpointStatus GameCamera::viewpointStatus() const { return core_->viewpointStatus(); }

CameraPose GameCamera::pose() const {
  const detail::Body& b = core_->body();
  return CameraPose{b.position.cast<float>(), static_cast<float>(b.yaw),
                    static_cast<float>(b.pitch)};
}
CameraPose GameCamera::desiredPose() const {
  const detail::Pose& d = core_->desired();
  return CameraPose{d.position.cast<float>(), static_cast<float>(d.yawDeg),
                    static_cast<float>(d.pitchDeg)};
}
CameraVelocity GameCamera::velocity() const {
  const detail::Body& b = core_->body();
  return CameraVelocity{b.velocity.cast<float>(), static_cast<float>(b.yawVelocity),
                        static_cast<float>(b.pitchVelocity)};
}
void GameCamera::snapToDesired() { core_->snapToDesired(); }

const CameraSettings& GameCamera::settings() const { return core_->settings(); }
void GameCamera::setSettings(const CameraSettings& settings) { core_->setSettings(settings); }
const CameraDiagnostics& GameCamera::diagnostics() const { return core_->diagnostics(); }
bool GameCamera::initialized() const { return core_->initialized(); }

}  // namespace gamecam
