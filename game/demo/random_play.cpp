// Random playthrough scripts: per-control tracks of events on whole frames, merged in time
// order and written with integer formatting (no locale, the same text everywhere).
#include "random_play.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <gamecam/game/avoidance.h>
#include <gamecam/levelgen/seeded_random.h>

namespace gamecam::game {
namespace {

/// One timeline entry: its frame, its track (the order of entries on one frame) and what it
/// sets, e.g. "left_stick: [0.50, 1.00]".
struct Entry {
  std::int64_t frame;
  int track;
  std::string body;
};

enum Track : int { kLeftStick, kRightStick, kDpad, kJump, kModeButton, kAvoidanceButton, kShot };

/// `units` / 10^decimals as fixed-point text, without "-0".
std::string Fixed(long long units, int decimals) {
  long long scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const long long a = units < 0 ? -units : units;
  std::string frac = std::to_string(a % scale);
  frac.insert(0, static_cast<std::size_t>(decimals) - frac.size(), '0');
  return (units < 0 ? "-" : "") + std::to_string(a / scale) + (decimals > 0 ? "." + frac : "");
}

/// Whole microseconds of frame `frame`, rounded down: the event then lands on exactly that
/// frame (the loader takes the first frame at or after at - 1e-9 s).
long long Micros(std::int64_t frame, int rate) { return frame * 1000000 / rate; }

/// A stick position from hundredths.
std::string Stick(long long x, long long y) { return "[" + Fixed(x, 2) + ", " + Fixed(y, 2) + "]"; }

/// The ", for: S" of a span of `frames` frames starting at `frame`.
std::string For(std::int64_t frame, std::int64_t frames, int rate) {
  return ", for: " + Fixed(Micros(frame + frames, rate) - Micros(frame, rate), 6);
}

/// Frames in [lo, hi] seconds, at least one.
std::int64_t Frames(SeededRandom& r, double lo, double hi, int rate) {
  const std::int64_t a = std::max<std::int64_t>(1, std::llround(lo * rate));
  const std::int64_t b = std::max<std::int64_t>(a, std::llround(hi * rate));
  return r.range(a, b);
}

/// A signed magnitude in hundredths: +-[lo, hi].
long long Signed(SeededRandom& r, int lo, int hi) {
  const long long v = r.range(lo, hi);
  return r.percent(50) ? v : -v;
}

/// Where the walk goes next, in hundredths of the stick. (One draw per statement: the order
/// of a call's arguments is the compiler's choice.)
std::string Walk(SeededRandom& r) {
  const int kind = static_cast<int>(r.range(0, 99));
  long long x = 0, y = 0;         // below 15: stand still
  if (kind >= 15 && kind < 45) {  // forward
    x = r.range(-20, 20);
    y = r.range(50, 100);
  } else if (kind >= 45 && kind < 62) {  // backward, into walls
    x = r.range(-20, 20);
    y = -r.range(50, 100);
  } else if (kind >= 62 && kind < 77) {  // strafe
    x = Signed(r, 50, 100);
    y = r.range(-15, 15);
  } else if (kind >= 77 && kind < 90) {  // diagonal
    x = Signed(r, 30, 100);
    y = Signed(r, 30, 100);
  } else if (kind >= 90) {  // slow
    x = Signed(r, 25, 50);
    y = Signed(r, 25, 50);
  }
  return Stick(x, y);
}

void LeftStick(SeededRandom& r, std::int64_t last, int rate, std::vector<Entry>& out) {
  for (std::int64_t f = 0; f < last;) {
    out.push_back({f, kLeftStick, "left_stick: " + Walk(r)});
    f += Frames(r, 0.3, 3.0, rate);
  }
}

/// The camera mode on frame `frame`, from the starting mode and the Y presses' frames (each
/// cycles first -> third -> isometric -> first person).
CameraMode ModeAt(CameraMode start, const std::vector<std::int64_t>& yPresses, std::int64_t frame) {
  int mode = static_cast<int>(start);
  for (std::int64_t p : yPresses) {
    if (p <= frame) mode = (mode + 1) % 3;
  }
  return static_cast<CameraMode>(mode);
}

/// Right-stick turns (x up to +-1 either way, 0.2-2 s) and short tilts (y +-0.3-1, 0.1-0.6 s:
/// the third-person angle at 78 deg/s per full stick, the look pitch in first person), 0.2-4 s
/// apart. The generator follows the angle the tilts give (from 30 deg, clamped to +-85) and
/// tilts like a player who comes back to where they like it: inside 5-60 deg either way at even
/// odds, outside it back towards it at 85 % (a fair coin would leave the camera at a limit).
/// Only third-person tilts change the angle (first person's look the player's pitch). Outside
/// the band the next move is a tilt, 0.2-1 s later.
void RightStick(SeededRandom& r, CameraMode start, const std::vector<std::int64_t>& yPresses,
                std::int64_t last, int rate, std::vector<Entry>& out) {
  double angle = 30.0;  // deg, as the tilts would leave the third-person angle
  for (std::int64_t f = Frames(r, 0.0, 2.0, rate); f < last;) {
    const bool away = angle < 5.0 || angle > 60.0;  // then the next move tilts back, soon
    const bool turn = !away && r.percent(65);
    std::int64_t span = turn ? Frames(r, 0.2, 2.0, rate) : Frames(r, 0.1, 0.6, rate);
    span = std::min(span, last - f);
    const long long x = turn ? Signed(r, 30, 100) : 0;
    const bool tilt = !turn || r.percent(20);
    if (turn && tilt) span = std::min(span, Frames(r, 0.1, 0.6, rate));  // a tilt is short
    long long y = 0;
    if (tilt) {
      const long long magnitude = turn ? r.range(30, 60) : r.range(30, 100);
      const long long raisePercent = angle < 5.0 ? 85 : angle > 60.0 ? 15 : 50;
      const bool raise = static_cast<long long>(r.range(0, 99)) < raisePercent;
      y = raise ? -magnitude : magnitude;  // stick up (+y) lowers the camera
      if (ModeAt(start, yPresses, f) == CameraMode::ThirdPerson) {
        angle = std::clamp(angle - double(y) / 100.0 * 78.0 * double(span) / rate, -85.0, 85.0);
      }
    }
    out.push_back({f, kRightStick, "right_stick: " + Stick(x, y) + For(f, span, rate)});
    f += span + (away ? Frames(r, 0.2, 1.0, rate) : Frames(r, 0.2, 4.0, rate));
  }
}

/// The distance a zoom mode keeps: its default, limits and the band a player returns to, m.
struct ZoomRange {
  double distance, min, max, low, high;
};

/// D-pad zoom holds of 0.05-0.4 s (25 m/s, the camera's zoom rate: 1.25-10 m), 2-12 s apart
/// (0.3-2 s while the distance is outside its band), each ending before the next Y press (so it
/// zooms one mode). The generator
/// follows the third-person and isometric distances the holds give (their defaults and clamps)
/// and zooms like a player who comes back to where they like it: inside a comfortable band
/// (3-20 m third person, 20-120 m isometric) either way at even odds, outside it back towards it
/// at 85 %. A fair coin instead would leave the distance at 1 m or 100 m most of a long run.
void Zoom(SeededRandom& r, CameraMode start, const std::vector<std::int64_t>& yPresses,
          std::int64_t last, int rate, std::vector<Entry>& out) {
  ZoomRange third{8.0, 1.0, 100.0, 3.0, 20.0}, iso{60.0, 5.0, 250.0, 20.0, 120.0};
  for (std::int64_t f = Frames(r, 1.0, 8.0, rate); f < last;) {
    std::int64_t span = std::min(Frames(r, 0.05, 0.4, rate), last - f);
    for (std::int64_t p : yPresses) {
      if (p > f) span = std::max<std::int64_t>(1, std::min(span, p - f));
    }
    const CameraMode mode = ModeAt(start, yPresses, f);
    ZoomRange* range = mode == CameraMode::ThirdPerson ? &third
                       : mode == CameraMode::Isometric ? &iso
                                                       : nullptr;
    const long long outPercent = !range                          ? 50
                                 : range->distance < range->low  ? 85
                                 : range->distance > range->high ? 15
                                                                 : 50;
    const bool zoomOut = static_cast<long long>(r.range(0, 99)) < outPercent;
    if (range) {
      const double change = 25.0 * double(span) / rate;
      range->distance =
          std::clamp(range->distance + (zoomOut ? change : -change), range->min, range->max);
    }
    const char* button = zoomOut ? "dpad_down" : "dpad_up";
    out.push_back({f, kDpad, std::string("hold: ") + button + For(f, span, rate)});
    const bool away = range && (range->distance < range->low || range->distance > range->high);
    f += span + (away ? Frames(r, 0.3, 2.0, rate) : Frames(r, 2.0, 12.0, rate));
  }
}

/// One-frame presses of `button` every [lo, hi] s, starting within the first `first` s.
void Presses(SeededRandom& r, const char* button, int track, double first, double lo, double hi,
             std::int64_t last, int rate, std::vector<Entry>& out) {
  for (std::int64_t f = Frames(r, 0.5, first, rate); f < last; f += Frames(r, lo, hi, rate)) {
    out.push_back({f, track, std::string("press: ") + button});
  }
}

/// Rounds of one X press per strategy, on alternate frames: each round ends on the strategy
/// it started from.
void AvoidanceRounds(SeededRandom& r, std::int64_t last, int rate, std::vector<Entry>& out) {
  const std::int64_t presses = static_cast<std::int64_t>(std::size(kAvoidanceNames));
  for (std::int64_t f = Frames(r, 2.0, 15.0, rate); f + 2 * (presses - 1) < last;
       f += 2 * presses + Frames(r, 8.0, 30.0, rate)) {
    for (std::int64_t i = 0; i < presses; ++i) {
      out.push_back({f + 2 * i, kAvoidanceButton, "press: x"});
    }
  }
}

void Shots(int count, std::int64_t last, std::vector<Entry>& out) {
  for (int i = 1; i <= count; ++i) {
    out.push_back({last * i / (count + 1), kShot, "screenshot: shot_" + std::to_string(i)});
  }
}

std::string Quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string Comment(const std::string& text) {
  std::string out = "# ";
  for (char c : text) {
    if (c == '\n') {
      out += "\n# ";
    } else {
      out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out + "\n";
}

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RandomPlayOptions: " + what);
}

void Validate(const RandomPlayOptions& o) {
  Check(std::isfinite(o.duration) && o.duration > 0 && o.duration <= 3600,
        "duration must be in (0, 3600] s");
  Check(!o.level.empty(), "level must name the level file");
  for (char c : o.level)
    Check(static_cast<unsigned char>(c) >= 0x20, "level has a control character");
  Check(std::isfinite(o.levelScale) && o.levelScale >= 1e-6 && o.levelScale <= 1e6,
        "levelScale must be in [1e-6, 1e6]");
  Check(o.spawnFeet.allFinite() && o.spawnFeet.cwiseAbs().maxCoeff() <= 1e6,
        "spawnFeet must be finite, each |coordinate| <= 1e6 m");
  Check(std::isfinite(o.spawnYawDeg), "spawnYawDeg must be finite");
  Check(o.frameRate >= 1 && o.frameRate <= 1000, "frameRate must be a whole number in [1, 1000]");
  Check(o.resolution.minCoeff() >= 16 && o.resolution.maxCoeff() <= 16384,
        "resolution must be in [16, 16384] each");
  Check(IsAvoidanceName(o.avoidance), "avoidance must be one of " + AvoidanceNameList(", "));
  Check(o.screenshots >= 0 && o.screenshots <= 1000, "screenshots must be in [0, 1000]");
}

std::string Header(const RandomPlayOptions& o) {
  double yaw = std::fmod(o.spawnYawDeg, 360.0);
  if (yaw > 180.0) yaw -= 360.0;
  if (yaw <= -180.0) yaw += 360.0;
  char scale[32];
  std::snprintf(scale, sizeof(scale), "%.9g", o.levelScale);
  auto m = [](double v) { return Fixed(std::llround(v * 10000.0), 4); };
  std::string h = Comment(
      "A random playthrough of seed " + std::to_string(o.seed) +
      ", generated by\n"
      "RandomPlayScript (game/demo/random_play.h; gamecam random writes these).\n"
      "A restless player: walks, backs and strafes every 0.3-3 s, turns and tilts the camera,\n"
      "zooms, jumps, cycles the camera mode with Y" +
      std::string(o.xPresses ? " and the avoidance with X (rounds of presses)" : "") + ".");
  if (!o.comment.empty()) h += Comment(o.comment);
  h += "level: " + Quoted(o.level) + "\n";
  h += std::string("level_up_axis: ") + (o.levelUpAxis == UpAxis::Z ? "z" : "y") + "\n";
  h += std::string("level_scale: ") + scale + "\n";
  if (o.levelGround) h += "level_ground: true\n";  // absent otherwise: older scripts unchanged
  h += "frame_rate: " + std::to_string(o.frameRate) + "\n";
  h += "duration: " + Fixed(std::llround(o.duration * 1e6), 6) + "\n";
  h += "resolution: [" + std::to_string(o.resolution.x()) + ", " +
       std::to_string(o.resolution.y()) + "]\n";
  h += "player: {position: [" + m(o.spawnFeet.x()) + ", " + m(o.spawnFeet.y()) + ", " +
       m(o.spawnFeet.z()) + "], yaw: " + Fixed(std::llround(yaw * 100.0), 2) + "}\n";
  h += "camera: {mode: " + std::string(CameraModeName(o.mode)) + ", avoidance: " + o.avoidance +
       "}\n";
  return h;
}

}  // namespace

std::string RandomPlayScript(const RandomPlayOptions& o) {
  Validate(o);
  const int rate = o.frameRate;
  // The last frame the script runs (see Script::frameCount); events start before it.
  const std::int64_t last = std::max<std::int64_t>(1, std::llround(std::floor(o.duration * rate)));
  std::vector<Entry> entries;
  auto stream = [&o](std::uint64_t track) { return SeededRandom(MixSeeds(o.seed, track + 1)); };
  SeededRandom walk = stream(kLeftStick), look = stream(kRightStick), zoom = stream(kDpad),
               jump = stream(kJump), mode = stream(kModeButton), avoid = stream(kAvoidanceButton);
  std::vector<Entry> modePresses;
  Presses(mode, "y", kModeButton, 10.0, 4.0, 20.0, last, rate, modePresses);
  std::vector<std::int64_t> yFrames;
  for (const Entry& e : modePresses) yFrames.push_back(e.frame);
  LeftStick(walk, last, rate, entries);
  RightStick(look, o.mode, yFrames, last, rate, entries);
  Presses(jump, "a", kJump, 6.0, 1.0, 8.0, last, rate, entries);
  Zoom(zoom, o.mode, yFrames, last, rate, entries);
  entries.insert(entries.end(), modePresses.begin(), modePresses.end());
  if (o.xPresses) AvoidanceRounds(avoid, last, rate, entries);
  Shots(o.screenshots, last, entries);
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.track < b.track;
  });
  std::string text = Header(o) + "timeline:\n";
  for (const Entry& e : entries) {
    text += "  - {at: " + Fixed(Micros(e.frame, rate), 6) + ", " + e.body + "}\n";
  }
  return text;
}

}  // namespace gamecam::game
