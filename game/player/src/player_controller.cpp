// PlayerController: input to wish velocity, yaw and pitch, and the split of dt into internal steps.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gamecam/game/player_controller.h>

#include "capsule_motion.h"

namespace gamecam::game {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Frame and step times closer than this are the same instant (float frame times such as 1/30
// do not add up exactly to whole steps).
constexpr double kSyncSeconds = 1e-6;

float finiteOrZero(float v) { return std::isfinite(v) ? v : 0.0f; }
float clampUnit(float v) { return std::fmax(-1.0f, std::fmin(1.0f, finiteOrZero(v))); }

btVector3 toBullet(const Eigen::Vector3f& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3f toEigen(const btVector3& v) { return Eigen::Vector3f(v.x(), v.y(), v.z()); }

// Throws when `value` is not finite or outside [min, max].
void require(const char* name, float value, float min, float max, const char* what) {
  if (std::isfinite(value) && value >= min && value <= max) return;
  std::ostringstream message;
  message << "PlayerSettings." << name << " = " << value << ": must be " << what;
  throw std::invalid_argument(message.str());
}

void validate(const PlayerSettings& s) {
  require("radius", s.radius, 1e-3f, 1e3f, "in [0.001, 1000] m (typically 0.2 .. 0.6)");
  require("height", s.height, 2 * s.radius, 1e4f, "at least 2 * radius, in m (typically 1.8)");
  require("walkSpeed", s.walkSpeed, 0, 1e3f, "in [0, 1000] m/s (typically 5)");
  require("strafeSpeed", s.strafeSpeed, 0, 1e3f, "in [0, 1000] m/s (typically 4)");
  require("turnRate", s.turnRate, 0, 1e5f, "in [0, 100000] deg/s (typically 180)");
  require("lookRate", s.lookRate, 0, 1e5f, "in [0, 100000] deg/s (typically 90)");
  require("maxPitchDeg", s.maxPitchDeg, 0, 89.9f, "in [0, 89.9] deg (typically 89)");
  require("jumpSpeed", s.jumpSpeed, 0, 1e3f, "in [0, 1000] m/s (typically 5.5)");
  require("gravity", s.gravity, 0, 1e3f, "in [0, 1000] m/s^2 (typically 9.81)");
  require("maxFallSpeed", s.maxFallSpeed, 1e-3f, 1e4f, "in [0.001, 10000] m/s (typically 50)");
  require("airAcceleration", s.airAcceleration, 0, 1e4f, "in [0, 10000] m/s^2 (typically 20)");
  require("stepHeight", s.stepHeight, 0, s.height / 2, "in [0, height / 2] m (typically 0.35)");
  require("snapDistance", s.snapDistance, 0, s.height, "in [0, height] m (typically 0.35)");
  require("maxSlopeDeg", s.maxSlopeDeg, 1, 85, "in [1, 85] deg (typically 45)");
  require("focusHeight", s.focusHeight, -1e4f, 1e4f, "finite, in m (typically 1.2)");
  require("skinWidth", s.skinWidth, 1e-5f, s.radius / 4,
          "in [0.00001, radius / 4] m (typically 0.005)");
  require("fixedStep", s.fixedStep, 1e-4f, 0.1f, "in [0.0001, 0.1] s (typically 1/60)");
  require("maxFrameTime", s.maxFrameTime, s.fixedStep, 1000 * s.fixedStep,
          "in [fixedStep, 1000 * fixedStep] s (typically 0.25)");
}

// Horizontal unit vectors of a heading in degrees: forward (cos h, 0, sin h) and right
// (-sin h, 0, cos h). Reduced to one turn first, in double, so a long-accumulated yaw keeps
// its precision.
void headingAxes(double yawDeg, btVector3* forward, btVector3* right) {
  const double radians = std::fmod(yawDeg, 360.0) * (kPi / 180.0);
  const float c = static_cast<float>(std::cos(radians));
  const float s = static_cast<float>(std::sin(radians));
  *forward = btVector3(c, 0, s);
  *right = btVector3(-s, 0, c);
}

}  // namespace

PlayerController::PlayerController(btCollisionWorld& world, const PlayerSettings& settings,
                                   const Eigen::Vector3f& feetPosition, float yawDeg)
    : settings_(settings) {
  validate(settings_);
  if (!feetPosition.allFinite()) {
    throw std::invalid_argument("PlayerController: the start feet position is not finite");
  }
  if (!std::isfinite(yawDeg)) {
    throw std::invalid_argument("PlayerController: the start yaw is not finite");
  }
  motion_ = std::make_unique<detail::CapsuleMotion>(world, settings_);
  teleport(feetPosition, yawDeg);
}

PlayerController::~PlayerController() = default;

void PlayerController::update(float dt, const PlayerInput& input) {
  if (!std::isfinite(dt) || dt <= 0) return;
  dt = std::fmin(dt, settings_.maxFrameTime);
  Eigen::Vector2f move(clampUnit(input.move.x()), clampUnit(input.move.y()));
  const float moveLength = move.norm();
  if (moveLength > 1) move /= moveLength;
  const float turn = clampUnit(input.turn);
  const float look = clampUnit(input.look);
  if (input.jump && !jumpHeld_) jumpPending_ = true;
  jumpHeld_ = input.jump;

  // The frame now ends at the update's time; run the fixed steps that end before it, and one
  // more if the frame ends inside a step.
  const double yawRate = static_cast<double>(turn) * settings_.turnRate;  // deg/s
  yawDeg_ += yawRate * dt;
  const double step = settings_.fixedStep;
  aheadSeconds_ -= dt;
  while (aheadSeconds_ < -kSyncSeconds) {
    // Walk along the heading at the step's middle (extrapolated with this frame's turn), so a
    // turning walk follows its arc closely and alike at any frame rate.
    btVector3 forward, right;
    headingAxes(yawDeg_ + yawRate * (aheadSeconds_ + step / 2), &forward, &right);
    const btVector3 wish =
        forward * (move.y() * settings_.walkSpeed) + right * (move.x() * settings_.strafeSpeed);
    previousFeet_ = toEigen(motion_->feet());
    motion_->step(static_cast<btScalar>(step), wish, jumpPending_);
    jumpPending_ = false;
    aheadSeconds_ += step;
  }
  if (aheadSeconds_ < kSyncSeconds) aheadSeconds_ = 0;
  pitchDeg_ =
      std::fmax(-settings_.maxPitchDeg,
                std::fmin(settings_.maxPitchDeg, pitchDeg_ + look * settings_.lookRate * dt));
  const Eigen::Vector3f shownBefore = shownFeet_;
  const Eigen::Vector3f latest = toEigen(motion_->feet());
  const float behind = static_cast<float>(aheadSeconds_ / step);  // of the latest step, [0, 1)
  shownFeet_ = behind == 0 ? latest : latest + (previousFeet_ - latest) * behind;
  velocity_ = (shownFeet_ - shownBefore) / dt;
}

void PlayerController::teleport(const Eigen::Vector3f& feetPosition, float yawDeg) {
  if (!feetPosition.allFinite() || !std::isfinite(yawDeg)) return;
  motion_->place(toBullet(feetPosition));
  yawDeg_ = yawDeg;
  aheadSeconds_ = 0;
  previousFeet_ = shownFeet_ = toEigen(motion_->feet());
  velocity_.setZero();
  jumpPending_ = false;
}

Eigen::Vector3f PlayerController::feetPosition() const { return shownFeet_; }

Eigen::Vector3f PlayerController::focusPoint() const {
  return feetPosition() + Eigen::Vector3f(0, settings_.focusHeight, 0);
}

float PlayerController::yawDeg() const { return static_cast<float>(yawDeg_); }

float PlayerController::pitchDeg() const { return pitchDeg_; }

Eigen::Vector3f PlayerController::orientation() const {
  const double yaw = std::fmod(yawDeg_, 360.0) * (kPi / 180.0);
  const double pitch = static_cast<double>(pitchDeg_) * (kPi / 180.0);
  return Eigen::Vector3f(static_cast<float>(std::cos(pitch) * std::cos(yaw)),
                         static_cast<float>(std::sin(pitch)),
                         static_cast<float>(std::cos(pitch) * std::sin(yaw)));
}

Eigen::Vector3f PlayerController::velocity() const { return velocity_; }

bool PlayerController::onGround() const { return motion_->onGround(); }

}  // namespace gamecam::game
