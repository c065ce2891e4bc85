// Dead-zone processing of stick positions (XNA / MonoGame's rule, XInput's constants).
#include <algorithm>
#include <cmath>

#include <gamecam/game/gamepad_dead_zone.h>

namespace gamecam::game {
namespace {

float Clamp(float v, float lo, float hi) {
  if (std::isnan(v)) return 0.0f;  // no NaN ever leaves GetState; NaN reads as at rest
  return std::min(std::max(v, lo), hi);
}

}  // namespace

float ApplyAxisDeadZone(float value, float deadZone) {
  if (value < -deadZone) {
    value += deadZone;
  } else if (value > deadZone) {
    value -= deadZone;
  } else {
    return 0.0f;
  }
  return value / (1.0f - deadZone);
}

Eigen::Vector2f ApplyStickDeadZone(const Eigen::Vector2f& raw, float deadZone,
                                   GamePadDeadZone mode) {
  Eigen::Vector2f p = raw;
  switch (mode) {
    case GamePadDeadZone::None:
      break;
    case GamePadDeadZone::IndependentAxes:
      p = Eigen::Vector2f(ApplyAxisDeadZone(raw.x(), deadZone),
                          ApplyAxisDeadZone(raw.y(), deadZone));
      break;
    case GamePadDeadZone::Circular: {
      const float length = raw.norm();
      if (!(length > deadZone)) {
        p.setZero();
      } else {
        const float newLength = (length - deadZone) / (1.0f - deadZone);
        p = raw * (newLength / length);
      }
      if (p.squaredNorm() > 1.0f) p.normalize();
      return p;
    }
  }
  return Eigen::Vector2f(Clamp(p.x(), -1.0f, 1.0f), Clamp(p.y(), -1.0f, 1.0f));
}

Buttons StickDirectionButtons(const Eigen::Vector2f& rawLeft, const Eigen::Vector2f& rawRight) {
  Buttons b = Buttons::None;
  const auto axis = [&b](float v, float deadZone, Buttons negative, Buttons positive) {
    if (v < -deadZone) {
      b |= negative;
    } else if (v > deadZone) {
      b |= positive;
    }
  };
  axis(rawLeft.x(), kLeftThumbDeadZone, Buttons::LeftThumbstickLeft, Buttons::LeftThumbstickRight);
  axis(rawLeft.y(), kLeftThumbDeadZone, Buttons::LeftThumbstickDown, Buttons::LeftThumbstickUp);
  axis(rawRight.x(), kRightThumbDeadZone, Buttons::RightThumbstickLeft,
       Buttons::RightThumbstickRight);
  axis(rawRight.y(), kRightThumbDeadZone, Buttons::RightThumbstickDown, Buttons::RightThumbstickUp);
  return b;
}

GamePadState ApplyDeadZone(const GamePadState& raw, GamePadDeadZone mode) {
  GamePadState s = raw;
  s.ThumbSticks.Left = ApplyStickDeadZone(raw.ThumbSticks.Left, kLeftThumbDeadZone, mode);
  s.ThumbSticks.Right = ApplyStickDeadZone(raw.ThumbSticks.Right, kRightThumbDeadZone, mode);
  s.Triggers.Left = Clamp(raw.Triggers.Left, 0.0f, 1.0f);
  s.Triggers.Right = Clamp(raw.Triggers.Right, 0.0f, 1.0f);
  s.StickDirections = StickDirectionButtons(raw.ThumbSticks.Left, raw.ThumbSticks.Right);
  return s;
}

}  // namespace gamecam::game
