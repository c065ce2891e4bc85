// Game-pad dead zones: XNA's GamePadDeadZone modes with XInput's thresholds and rescaling.
//
// The rule (as XNA and MonoGame apply it, MonoGame's GamePadThumbSticks):
//  - IndependentAxes (the default of GetState): each axis v separately; |v| <= d -> 0, else
//    (v - sign(v) d) / (1 - d), i.e. the live range (d, 1] is stretched back onto (0, 1];
//    then each axis is clamped to [-1, 1].
//  - Circular: the stick vector p; |p| <= d -> 0, else p scaled to length (|p| - d) / (1 - d);
//    then a result longer than 1 is normalised.
//  - None: raw positions, each axis clamped to [-1, 1].
// d is XInput's XINPUT_GAMEPAD_LEFT_THUMB_DEADZONE / 32767 for the left stick and
// XINPUT_GAMEPAD_RIGHT_THUMB_DEADZONE / 32767 for the right one. Triggers are only clamped to
// [0, 1]; XINPUT_GAMEPAD_TRIGGER_THRESHOLD / 255 decides when a trigger counts as a button.
#pragma once

#include <Eigen/Core>

#include <gamecam/game/gamepad_state.h>

namespace gamecam::game {

/// How GamePad::GetState processes stick positions near the centre (XNA's GamePadDeadZone).
enum class GamePadDeadZone {
  None,             ///< raw positions (clamped per axis to [-1, 1])
  IndependentAxes,  ///< each axis compared to the dead zone on its own (the default)
  Circular,         ///< the stick's distance from the centre compared to the dead zone
};

/// Left-stick dead zone: XInput's 7849 / 32767 (about 0.2395).
inline constexpr float kLeftThumbDeadZone = 7849.0f / 32767.0f;
/// Right-stick dead zone: XInput's 8689 / 32767 (about 0.2652).
inline constexpr float kRightThumbDeadZone = 8689.0f / 32767.0f;
/// Trigger position above which a trigger counts as a pressed button: XInput's 30 / 255.
inline constexpr float kTriggerThreshold = 30.0f / 255.0f;

/// One axis with the independent-axes rule: 0 inside [-deadZone, deadZone], else rescaled
/// from (deadZone, 1] onto (0, 1] (sign kept). Not clamped.
float ApplyAxisDeadZone(float value, float deadZone);

/// A raw stick position processed with `mode` and `deadZone` (in [0, 1)), clamped as XNA does.
Eigen::Vector2f ApplyStickDeadZone(const Eigen::Vector2f& raw, float deadZone,
                                   GamePadDeadZone mode);

/// The stick-direction virtual buttons of raw stick positions (XNA: independent-axes
/// thresholds, whatever the dead zone mode).
Buttons StickDirectionButtons(const Eigen::Vector2f& rawLeft, const Eigen::Vector2f& rawRight);

/// A raw pad state as XNA's GetState returns it: sticks processed with `mode`, triggers
/// clamped to [0, 1], StickDirections computed from the raw sticks.
GamePadState ApplyDeadZone(const GamePadState& raw, GamePadDeadZone mode);

}  // namespace gamecam::game
