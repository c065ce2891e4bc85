// Script: a playthrough script (YAML, interfaces.md §3) loaded and fully validated.
//
// Schema (unknown keys are errors; `level`, `duration` and `timeline` are required):
//   level: PATH                 level file, relative to the script file; must exist
//   level_up_axis: y | z        the level file's up axis (default y; z for Z-up sources)
//   level_scale: S              metres per level unit, in [1e-6, 1e6] (default 1)
//   level_ground: true|false    true: a solid ground plane under the level, 2 cm below its
//                               lowest point, for a single model with no floor around it
//                               (default false)
//   strict_assets: true|false   true: a missing or unreadable texture is an error instead of
//                               a warning (default false)
//   frame_rate: HZ              whole number in [1, 1000] (default 60)
//   duration: SECONDS           in (0, 3600]
//   resolution: [W, H]          whole numbers in [16, 16384] (default [1280, 720])
//   player: {position: [x, y, z], yaw: DEG}   start; |x|,|y|,|z| <= 1e6, yaw in [-360, 360]
//                                              (default origin, yaw 0)
//   camera:                     every key optional; absent means "the camera's default"
//     mode: first_person | third_person | isometric
//     tpc_angle: DEG in [-89, 89]      tpc_distance: M in (0, 1000]
//     ic_distance: M in (0, 10000]     ic_look_dir: [x, y, z] finite, not zero
//     fpc_offset: [x, y, z] each in [-100, 100]
//     avoidance: one of kAvoidanceNames (avoidance.h)
//   timeline: [EVENT, ...]      in time order; may be empty
// EVENT is a map with `at: SECONDS` (in [0, duration]) and at least one of
//   left_stick: [x, y], right_stick: [x, y]   raw stick positions, each axis in [-1, 1]
//   left_trigger: V, right_trigger: V          in [0, 1]
//   press: BUTTON(S), hold: BUTTON(S), release: BUTTON(S)   a name or a list of names:
//       a b x y back start left_shoulder right_shoulder left_stick_button
//       right_stick_button dpad_up dpad_down dpad_left dpad_right
//   for: SECONDS (> 0)          how long the event's sticks, triggers and holds last
//   screenshot: NAME            [A-Za-z0-9_.-]+, no leading '.', no "..", no ".png", unique
//   mode: first_person | third_person | isometric
//   avoidance: one of kAvoidanceNames
// What the timeline does frame by frame is documented in simulated_pad.h (pad input) and
// script_events.h (screenshot, mode, avoidance).
//
// Numbers are plain decimal YAML numbers (quoted numbers, .nan, .inf, hex are errors).
// Anchors, aliases, tags, several documents, files over 1 MiB, nesting deeper than
// kMaxScriptNesting and timelines longer than kMaxScriptEvents are rejected. Every problem throws
// ScriptError (script_error.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <gamecam/game/camera_mode.h>
#include <gamecam/game/gamepad_state.h>
#include <gamecam/game/script_error.h>
#include <gamecam/game/up_axis.h>  // UpAxis, shared with the level loader (game/level)

namespace gamecam::game {

/// Largest script file accepted, in bytes (1 MiB).
inline constexpr std::size_t kMaxScriptBytes = 1024 * 1024;
/// Deepest nesting of lists and maps accepted (the schema itself needs 4: top level, timeline,
/// event, stick).
inline constexpr int kMaxScriptNesting = 32;
/// Most timeline events accepted (a 60-minute `gamecam random --x-presses` script has about
/// 6,200): a longer timeline is refused while it is read, before its events are stored.
inline constexpr std::size_t kMaxScriptEvents = 20000;

/// Where and how the player starts.
struct PlayerStart {
  Eigen::Vector3f position{0.0f, 0.0f, 0.0f};  ///< m, world position of the player's feet
  float yawDeg = 0.0f;                         ///< deg, heading (positive turns right)
};

/// Camera settings a script may give; nullopt means "keep the camera's default".
struct ScriptCamera {
  std::optional<CameraMode> mode;            ///< starting mode
  std::optional<float> tpcAngle;             ///< deg, third-person elevation
  std::optional<float> tpcDistance;          ///< m, third-person distance
  std::optional<float> icDistance;           ///< m, isometric distance
  std::optional<Eigen::Vector3f> icLookDir;  ///< isometric look direction (not normalised)
  std::optional<Eigen::Vector3f> fpcOffset;  ///< m, first-person eye offset
  std::optional<std::string> avoidance;      ///< one of kAvoidanceNames
};

/// One timeline entry, as written (the loader has checked it; see simulated_pad.h).
struct TimelineEvent {
  double at = 0.0;                            ///< s, when it happens
  std::optional<double> forSeconds;           ///< s, `for`: how long sticks/triggers/holds last
  std::optional<Eigen::Vector2f> leftStick;   ///< raw left stick position
  std::optional<Eigen::Vector2f> rightStick;  ///< raw right stick position
  std::optional<float> leftTrigger;           ///< left trigger in [0, 1]
  std::optional<float> rightTrigger;          ///< right trigger in [0, 1]
  std::vector<Buttons> press;                 ///< buttons down for exactly one frame
  std::vector<Buttons> hold;                  ///< buttons held down
  std::vector<Buttons> release;               ///< buttons let go
  std::optional<std::string> screenshot;      ///< screenshot file name (without .png)
  std::optional<CameraMode> mode;             ///< the game sets the camera mode directly
  std::optional<std::string> avoidance;       ///< the game sets the avoidance strategy
  int line = 0;                               ///< 1-based line of the event in the script
};

/// A loaded, validated playthrough script.
struct Script {
  std::string path;                       ///< the script file as given
  std::string level;                      ///< level file, resolved against the script folder
  UpAxis levelUpAxis = UpAxis::Y;         ///< up axis of the level file
  double levelScale = 1.0;                ///< metres per level-file unit
  bool levelGround = false;               ///< a solid ground plane under the level (level_ground)
  bool strictAssets = false;              ///< a texture that cannot be used is an error
  int frameRate = 60;                     ///< Hz, the fixed time step is 1 / frameRate
  double duration = 0.0;                  ///< s, simulated length of the playthrough
  Eigen::Vector2i resolution{1280, 720};  ///< pixels, width and height
  PlayerStart player;                     ///< start position and heading
  ScriptCamera camera;                    ///< camera settings (nullopt: camera default)
  std::vector<TimelineEvent> timeline;    ///< events in time order

  /// Frames the playthrough runs: frames 0..N-1, the last being the first frame at or after
  /// `duration` (the rule events land by), so every event in [0, duration] happens.
  /// N = duration * frameRate + 1 when duration is a whole number of steps (1201 for 20 s at
  /// 60 Hz: t = 0, 1/60, ..., 20).
  std::int64_t frameCount() const;
  /// s, time of frame `frame`: frame / frameRate.
  double frameTime(std::int64_t frame) const;
};

/// Options of the script loader.
struct ScriptOptions {
  bool checkLevelExists = true;  ///< false: do not look at the file system for `level`
};

/// Reads and validates the script file `path`. Throws ScriptError (never anything else except
/// std::bad_alloc).
Script LoadScript(const std::string& path, const ScriptOptions& options = {});

/// Validates script text as if read from `pathForMessages` (used in messages and to resolve
/// `level`). Throws ScriptError.
Script ParseScript(std::string_view text, const std::string& pathForMessages,
                   const ScriptOptions& options = {});

/// The script name of a button ("a", "dpad_up", "left_stick_button", ...), or "" if a script
/// cannot name it.
std::string_view ScriptButtonName(Buttons button);

}  // namespace gamecam::game
