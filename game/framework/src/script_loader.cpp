// Script loader: a YamlNode tree checked against the schema (script.h) into a Script.
//
// Every problem throws ScriptError at the offending node. Keys are handled in file order, so
// the first problem in the file is usually the one reported; checks that need several keys
// (event times against `duration`, frames against `frame_rate`, the level file on disk) run
// after the whole file has been read.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <system_error>
#include <utility>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/game_time.h>
#include <gamecam/game/script.h>

#include "button_names.h"
#include "yaml_tree.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using detail::Pos;
using detail::YamlNode;
using Kind = YamlNode::Kind;

// ---------------------------------------------------------------------------------------------
// Text helpers

/// `s` made printable and cut to `limit` characters, for messages.
std::string Shown(std::string_view s, std::size_t limit = 40) {
  std::string out;
  for (char c : s) {
    if (out.size() >= limit) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? '?' : c;
  }
  return out;
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Join(const std::vector<std::string_view>& names, std::string_view sep) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

/// "is a list", "has no value", "is 'abc'", "is the quoted text "0.5"".
std::string Is(const YamlNode& n) {
  switch (n.kind) {
    case Kind::Null:
      return n.implicitNull ? "has no value" : "is null";
    case Kind::Scalar:
      return n.quoted ? "is the quoted text \"" + Shown(n.value) + "\""
                      : "is '" + Shown(n.value) + "'";
    case Kind::Sequence:
      return "is a list";
    case Kind::Map:
      return "is a map";
  }
  return "is unreadable";
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  if (a.size() > 64 || b.size() > 64) return 99;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" for the closest of `names`, or "" if none is close.
std::string Suggest(std::string_view word, const std::vector<std::string_view>& names) {
  std::string_view best;
  std::size_t bestDistance = 3;
  for (std::string_view n : names) {
    const std::size_t d = EditDistance(word, n);
    const std::size_t allowed = std::max<std::size_t>(1, n.size() / 3);
    if (d < bestDistance && d <= allowed && d < n.size()) {
      best = n;
      bestDistance = d;
    }
  }
  return best.empty() ? "" : " (did you mean '" + std::string(best) + "'?)";
}

// ---------------------------------------------------------------------------------------------
// Numbers

enum class NumberParse { Ok, NotNumber, NonFinite, Unrepresentable };

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// A YAML decimal number: [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?.
/// .inf / .nan (any case, signed) and inf / nan / infinity are NonFinite.
NumberParse ParseDecimal(std::string_view s, double& out) {
  std::string lower;
  for (char c : s.substr(0, 16)) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
  std::string_view unsignedLower = lower;
  if (!unsignedLower.empty() && (unsignedLower[0] == '+' || unsignedLower[0] == '-')) {
    unsignedLower.remove_prefix(1);
  }
  for (std::string_view word : {".inf", ".nan", "inf", "nan", "infinity"}) {
    if (s.size() <= 16 && unsignedLower == word) return NumberParse::NonFinite;
  }
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t mantissa = i;
  std::size_t digits = 0;
  while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0 || i == mantissa) return NumberParse::NotNumber;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t expDigits = 0;
    while (i < s.size() && IsDigit(s[i])) ++i, ++expDigits;
    if (expDigits == 0) return NumberParse::NotNumber;
  }
  if (i != s.size()) return NumberParse::NotNumber;
  std::string_view text = s;
  if (text[0] == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberParse::Unrepresentable;
  if (ec != std::errc() || end != text.data() + text.size()) return NumberParse::NotNumber;
  if (!std::isfinite(v)) return NumberParse::Unrepresentable;
  out = v;
  return NumberParse::Ok;
}

/// A closed or open interval.
struct Range {
  double lo;
  double hi;
  bool loOpen = false;
  bool hiOpen = false;
  bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  std::string text() const {
    return std::string(loOpen ? "(" : "[") + Num(lo) + ", " + Num(hi) + (hiOpen ? ")" : "]");
  }
};

// ---------------------------------------------------------------------------------------------
// Schema

const std::vector<std::string_view> kTopKeys = {
    "level",    "level_up_axis", "level_scale", "level_ground", "strict_assets", "frame_rate",
    "duration", "resolution",    "player",      "camera",       "timeline"};
const std::vector<std::string_view> kPlayerKeys = {"position", "yaw"};
const std::vector<std::string_view> kCameraKeys = {
    "mode", "tpc_angle", "tpc_distance", "ic_distance", "ic_look_dir", "fpc_offset", "avoidance"};
const std::vector<std::string_view> kEventKeys = {
    "at",    "for",  "left_stick", "right_stick", "left_trigger", "right_trigger",
    "press", "hold", "release",    "screenshot",  "mode",         "avoidance"};
const std::vector<std::string_view> kEventActions(kEventKeys.begin() + 2, kEventKeys.end());
const std::vector<std::string_view> kModeNames = {"first_person", "third_person", "isometric"};
const std::vector<std::string_view> kUpAxisNames = {"y", "z"};

std::vector<std::string_view> ButtonNames() {
  std::vector<std::string_view> names;
  for (const auto& b : detail::kScriptButtons) names.push_back(b.name);
  return names;
}

std::vector<std::string_view> AvoidanceNames() {
  return std::vector<std::string_view>(std::begin(kAvoidanceNames), std::end(kAvoidanceNames));
}

// Controls a timeline event can set, for the "twice on one frame" and press checks.
enum Control : int {
  kLeftStickControl,
  kRightStickControl,
  kLeftTriggerControl,
  kRightTriggerControl,
  kFirstButtonControl,
  kModeControl = kFirstButtonControl + detail::kNumScriptButtons,
  kAvoidanceControl,
  kNumControls,
};

enum class Act { Set, Hold, Press, Release };

struct ControlUse {
  int control;
  Act act;
  Pos pos;
  std::string name;  // for messages: "left_stick", "press: y"
};

struct EventRecord {
  TimelineEvent event;
  Pos pos;
  Pos atPos;
  Pos forPos;
  Pos screenshotPos;
  std::vector<ControlUse> uses;
};

class Loader {
 public:
  Loader(const std::string& file, const ScriptOptions& options) : file_(file), options_(options) {}

  Script Load(const YamlNode& root) {
    Script script;
    script.path = file_;
    const std::string topExpected = "a map with the keys " + Join(kTopKeys, ", ") +
                                    " (level, duration and timeline are required)";
    if (root.kind == Kind::Null && root.implicitNull) {
      Fail(root.pos, "the script is empty", topExpected);
    }
    if (root.kind != Kind::Map) Fail(root.pos, "the top level " + Is(root), topExpected);

    const YamlNode* levelNode = nullptr;
    const YamlNode* timelineNode = nullptr;
    bool haveDuration = false;
    ForEachKey(
        root, "the top level", kTopKeys,
        [&](std::string_view key, const YamlNode&, const YamlNode& v, Pos p) {
          if (key == "level") {
            script.level = Text(v, p, "level", "the level file's path, relative to the script");
            levelNode = &v;
            levelPos_ = p;
          } else if (key == "level_up_axis") {
            script.levelUpAxis =
                Name(v, p, "level_up_axis", kUpAxisNames) == "z" ? UpAxis::Z : UpAxis::Y;
          } else if (key == "level_scale") {
            script.levelScale =
                Number(v, p, "level_scale", Range{1e-6, 1e6}, "metres per level unit");
          } else if (key == "level_ground") {
            script.levelGround = Boolean(v, p, "level_ground");
          } else if (key == "strict_assets") {
            script.strictAssets = Boolean(v, p, "strict_assets");
          } else if (key == "frame_rate") {
            script.frameRate = WholeNumber(v, p, "frame_rate", 1, 1000, "frames per second");
          } else if (key == "duration") {
            script.duration = Number(v, p, "duration", Range{0, 3600, true}, "seconds");
            haveDuration = true;
          } else if (key == "resolution") {
            const auto r =
                Numbers<2>(v, p, "resolution", Range{16, 16384}, "[width, height]", "pixels", true);
            script.resolution = Eigen::Vector2i(static_cast<int>(r[0]), static_cast<int>(r[1]));
          } else if (key == "player") {
            script.player = Player(v, p);
          } else if (key == "camera") {
            script.camera = Camera(v, p);
          } else if (key == "timeline") {
            timelineNode = &v;
            ReadTimeline(v, p);
          }
        });

    const auto required = [&](bool present, std::string_view key, const std::string& form) {
      if (!present) {
        Fail(root.pos, "the required key '" + std::string(key) + "' is missing", form);
      }
    };
    required(levelNode != nullptr, "level", "level: PATH (the level file, relative to the script)");
    required(haveDuration, "duration", "duration: SECONDS (the length of the playthrough)");
    required(timelineNode != nullptr, "timeline",
             "timeline: a list of events (timeline: [] for none)");

    CheckTimeline(script.frameRate, script.duration);
    for (EventRecord& r : events_) script.timeline.push_back(std::move(r.event));

    script.level = ResolveLevel(script.level);
    return script;
  }

 private:
  [[noreturn]] void Fail(Pos p, const std::string& problem, const std::string& expected) const {
    throw ScriptError(file_, p.line, p.column, problem, expected);
  }

  /// Where to point for a value: the key when nothing was written after it.
  static Pos ValuePos(const YamlNode& key, const YamlNode& value) {
    return value.kind == Kind::Null && value.implicitNull ? key.pos : value.pos;
  }

  /// Calls f(name, keyNode, valueNode, valuePos) for each entry of `map` in file order, after
  /// checking the keys are plain names from `allowed`, each given once.
  template <class F>
  void ForEachKey(const YamlNode& map, const std::string& where,
                  const std::vector<std::string_view>& allowed, F&& f) {
    std::map<std::string, int, std::less<>> seen;
    for (std::size_t i = 0; i + 1 < map.children.size(); i += 2) {
      const YamlNode& k = map.children[i];
      const YamlNode& v = map.children[i + 1];
      if (k.kind != Kind::Scalar) {
        Fail(k.pos, "a key in " + where + " " + Is(k), "a key name, one of " + Join(allowed, ", "));
      }
      if (std::find(allowed.begin(), allowed.end(), k.value) == allowed.end()) {
        Fail(k.pos, "unknown key '" + Shown(k.value) + "' in " + where + Suggest(k.value, allowed),
             "one of " + Join(allowed, ", "));
      }
      const auto [it, inserted] = seen.emplace(k.value, k.pos.line);
      if (!inserted) {
        Fail(k.pos,
             "duplicate key '" + k.value + "' in " + where + " (first given on line " +
                 std::to_string(it->second) + ")",
             "each key at most once");
      }
      f(std::string_view(k.value), k, v, ValuePos(k, v));
    }
  }

  double Number(const YamlNode& v, Pos p, const std::string& label, Range range,
                const std::string& unit) const {
    const std::string expected = "a number in " + range.text() + " (" + unit + ")";
    const double x = FiniteNumber(v, p, label, expected);
    if (!range.contains(x)) Fail(p, label + " " + Shown(v.value) + " is out of range", expected);
    return x;
  }

  /// Any finite number; `expected` says what was wanted.
  double FiniteNumber(const YamlNode& v, Pos p, const std::string& label,
                      const std::string& expected) const {
    if (v.kind != Kind::Scalar) Fail(p, label + " " + Is(v), expected);
    double x = 0.0;
    const NumberParse parsed = ParseDecimal(v.value, x);
    if (v.quoted) {
      Fail(p, label + " " + Is(v),
           parsed == NumberParse::Ok ? expected + ", written without quotes" : expected);
    }
    switch (parsed) {
      case NumberParse::Ok:
        break;
      case NumberParse::NotNumber:
        Fail(p, label + " " + Is(v) + ", not a number", expected);
      case NumberParse::NonFinite:
        Fail(p, label + " is " + Shown(v.value) + ", not a finite number", expected);
      case NumberParse::Unrepresentable:
        Fail(p, label + " " + Shown(v.value) + " is too large or too small", expected);
    }
    return x;
  }

  int WholeNumber(const YamlNode& v, Pos p, const std::string& label, int lo, int hi,
                  const std::string& unit) const {
    const std::string expected =
        "a whole number in " + Range{double(lo), double(hi)}.text() + " (" + unit + ")";
    const double x = FiniteNumber(v, p, label, expected);
    if (x != std::floor(x))
      Fail(p, label + " " + Shown(v.value) + " is not a whole number", expected);
    if (x < lo || x > hi) Fail(p, label + " " + Shown(v.value) + " is out of range", expected);
    return static_cast<int>(x);
  }

  template <int N>
  std::array<double, N> Numbers(const YamlNode& v, Pos p, const std::string& label, Range range,
                                const std::string& form, const std::string& unit,
                                bool whole = false) const {
    const std::string expected = "a list of " + std::to_string(N) + " " +
                                 (whole ? "whole numbers " : "numbers ") + form + ", each in " +
                                 range.text() + " (" + unit + ")";
    if (v.kind != Kind::Sequence) Fail(p, label + " " + Is(v), expected);
    if (static_cast<int>(v.children.size()) != N) {
      Fail(p,
           label + " has " + std::to_string(v.children.size()) +
               (v.children.size() == 1 ? " item" : " items"),
           expected);
    }
    std::array<double, N> out{};
    for (int i = 0; i < N; ++i) {
      const YamlNode& item = v.children[static_cast<std::size_t>(i)];
      const std::string itemLabel = label + "[" + std::to_string(i) + "]";
      out[static_cast<std::size_t>(i)] =
          whole ? WholeNumber(item, item.pos, itemLabel, static_cast<int>(range.lo),
                              static_cast<int>(range.hi), unit)
                : Number(item, item.pos, itemLabel, range, unit);
    }
    return out;
  }

  Eigen::Vector3f Vector3(const YamlNode& v, Pos p, const std::string& label, Range range,
                          const std::string& unit) const {
    const auto a = Numbers<3>(v, p, label, range, "[x, y, z]", unit);
    return Eigen::Vector3d(a[0], a[1], a[2]).cast<float>();
  }

  Eigen::Vector2f Stick(const YamlNode& v, Pos p, const std::string& label) const {
    const auto a = Numbers<2>(v, p, label, Range{-1, 1}, "[x, y]", "raw stick position");
    return Eigen::Vector2d(a[0], a[1]).cast<float>();
  }

  std::string Text(const YamlNode& v, Pos p, const std::string& label,
                   const std::string& what) const {
    if (v.kind != Kind::Scalar) Fail(p, label + " " + Is(v), what);
    if (v.value.empty()) Fail(p, label + " is empty", what);
    return v.value;
  }

  bool Boolean(const YamlNode& v, Pos p, const std::string& label) const {
    const std::string expected = "true or false, without quotes";
    if (v.kind != Kind::Scalar || v.quoted) Fail(p, label + " " + Is(v), expected);
    if (v.value == "true") return true;
    if (v.value == "false") return false;
    Fail(p, label + " '" + Shown(v.value) + "' is not true or false", expected);
  }

  std::string Name(const YamlNode& v, Pos p, const std::string& label,
                   const std::vector<std::string_view>& names) const {
    const std::string expected = "one of " + Join(names, " | ");
    const std::string s = Text(v, p, label, expected);
    if (std::find(names.begin(), names.end(), s) == names.end()) {
      Fail(p, "unknown " + label + " '" + Shown(s) + "'" + Suggest(s, names), expected);
    }
    return s;
  }

  CameraMode Mode(const YamlNode& v, Pos p, const std::string& label) const {
    return *ParseCameraMode(Name(v, p, label, kModeNames));
  }

  PlayerStart Player(const YamlNode& v, Pos p) {
    if (v.kind != Kind::Map) {
      Fail(p, "player " + Is(v), "a map like {position: [0, 0, 0], yaw: 0}");
    }
    PlayerStart start;
    ForEachKey(v, "player", kPlayerKeys,
               [&](std::string_view key, const YamlNode&, const YamlNode& value, Pos vp) {
                 if (key == "position") {
                   start.position = Vector3(value, vp, "player.position", Range{-1e6, 1e6}, "m");
                 } else {
                   start.yawDeg = static_cast<float>(
                       Number(value, vp, "player.yaw", Range{-360, 360}, "degrees"));
                 }
               });
    return start;
  }

  ScriptCamera Camera(const YamlNode& v, Pos p) {
    if (v.kind != Kind::Map) {
      Fail(p, "camera " + Is(v), "a map with the keys " + Join(kCameraKeys, ", "));
    }
    ScriptCamera cam;
    ForEachKey(v, "camera", kCameraKeys,
               [&](std::string_view key, const YamlNode&, const YamlNode& value, Pos vp) {
                 if (key == "mode") {
                   cam.mode = Mode(value, vp, "camera.mode");
                 } else if (key == "tpc_angle") {
                   cam.tpcAngle = static_cast<float>(
                       Number(value, vp, "camera.tpc_angle", Range{-89, 89}, "degrees"));
                 } else if (key == "tpc_distance") {
                   cam.tpcDistance = static_cast<float>(
                       Number(value, vp, "camera.tpc_distance", Range{0, 1000, true}, "m"));
                 } else if (key == "ic_distance") {
                   cam.icDistance = static_cast<float>(
                       Number(value, vp, "camera.ic_distance", Range{0, 10000, true}, "m"));
                 } else if (key == "ic_look_dir") {
                   const Eigen::Vector3f d =
                       Vector3(value, vp, "camera.ic_look_dir", Range{-1e6, 1e6}, "direction");
                   if (!(d.norm() > 1e-6f)) {
                     Fail(vp, "camera.ic_look_dir is the zero vector",
                          "a direction, e.g. [-1, -1, -1]");
                   }
                   cam.icLookDir = d;
                 } else if (key == "fpc_offset") {
                   cam.fpcOffset = Vector3(value, vp, "camera.fpc_offset", Range{-100, 100}, "m");
                 } else {
                   cam.avoidance = Name(value, vp, "camera.avoidance", AvoidanceNames());
                 }
               });
    return cam;
  }

  void ReadButtons(const YamlNode& v, Pos p, const std::string& label, Act act,
                   std::vector<game::Buttons>& out, std::vector<ControlUse>& uses) const {
    const std::string expected =
        "a button name or a list of them, each one of " + Join(ButtonNames(), ", ");
    std::vector<std::pair<const YamlNode*, Pos>> items;
    if (v.kind == Kind::Sequence) {
      if (v.children.empty()) Fail(p, label + " is an empty list", expected);
      for (const YamlNode& item : v.children) items.emplace_back(&item, item.pos);
    } else {
      items.emplace_back(&v, p);
    }
    for (const auto& [item, ip] : items) {
      const std::string name = Text(*item, ip, label, expected);
      int index = -1;
      for (int i = 0; i < detail::kNumScriptButtons; ++i) {
        if (detail::kScriptButtons[i].name == name) index = i;
      }
      if (index < 0) {
        Fail(ip, "unknown button '" + Shown(name) + "' in " + label + Suggest(name, ButtonNames()),
             expected);
      }
      out.push_back(detail::kScriptButtons[index].button);
      uses.push_back(ControlUse{kFirstButtonControl + index, act, ip, label + ": " + name});
    }
  }

  void CheckScreenshotName(const std::string& name, Pos p) const {
    const std::string expected =
        "a plain file name of letters, digits, '_', '-' and '.', without a folder or the .png "
        "extension (the game adds it)";
    if (name.size() > 100) Fail(p, "the screenshot name is longer than 100 characters", expected);
    for (char c : name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || IsDigit(c) || c == '_' ||
                      c == '-' || c == '.';
      if (!ok) {
        const auto u = static_cast<unsigned char>(c);
        const std::string shown = (u < 0x20 || u >= 0x7f) ? "a control or non-ASCII character"
                                                          : "'" + std::string(1, c) + "'";
        Fail(p, "the screenshot name '" + Shown(name) + "' contains " + shown, expected);
      }
    }
    if (name[0] == '.') {
      Fail(p, "the screenshot name '" + Shown(name) + "' starts with '.'", expected);
    }
    if (name.find("..") != std::string::npos) {
      Fail(p, "the screenshot name '" + Shown(name) + "' contains '..'", expected);
    }
    if (name.size() >= 4) {
      std::string ext = name.substr(name.size() - 4);
      for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
      if (ext == ".png") {
        Fail(p, "the screenshot name '" + Shown(name) + "' ends in .png", expected);
      }
    }
  }

  void ReadTimeline(const YamlNode& v, Pos p) {
    if (v.kind != Kind::Sequence) {
      Fail(p, "timeline " + Is(v), "a list of events, e.g. - {at: 0.0, left_stick: [0, 1]}");
    }
    for (std::size_t i = 0; i < v.children.size(); ++i) {
      const YamlNode& item = v.children[i];
      const std::string label = "timeline[" + std::to_string(i) + "]";
      if (item.kind != Kind::Map) {
        Fail(item.pos, label + " " + Is(item), "an event map like {at: 1.5, press: a}");
      }
      EventRecord r;
      r.pos = item.pos;
      r.event.line = item.pos.line;
      bool haveAt = false;
      bool haveFor = false;
      bool haveAction = false;
      ForEachKey(
          item, label, kEventKeys,
          [&](std::string_view key, const YamlNode&, const YamlNode& value, Pos vp) {
            TimelineEvent& e = r.event;
            const std::string name = label + "." + std::string(key);
            haveAction = haveAction || (key != "at" && key != "for");
            if (key == "at") {
              // The range [0, duration] is checked once the whole file is read.
              e.at = FiniteNumber(value, vp, name, "a time in seconds from the start");
              r.atPos = vp;
              haveAt = true;
            } else if (key == "for") {
              e.forSeconds = Number(value, vp, name, Range{0, 3600, true}, "seconds");
              r.forPos = vp;
              haveFor = true;
            } else if (key == "left_stick") {
              e.leftStick = Stick(value, vp, name);
              r.uses.push_back(ControlUse{kLeftStickControl, Act::Set, vp, "left_stick"});
            } else if (key == "right_stick") {
              e.rightStick = Stick(value, vp, name);
              r.uses.push_back(ControlUse{kRightStickControl, Act::Set, vp, "right_stick"});
            } else if (key == "left_trigger") {
              e.leftTrigger = static_cast<float>(Number(value, vp, name, Range{0, 1}, "trigger"));
              r.uses.push_back(ControlUse{kLeftTriggerControl, Act::Set, vp, "left_trigger"});
            } else if (key == "right_trigger") {
              e.rightTrigger = static_cast<float>(Number(value, vp, name, Range{0, 1}, "trigger"));
              r.uses.push_back(ControlUse{kRightTriggerControl, Act::Set, vp, "right_trigger"});
            } else if (key == "press") {
              ReadButtons(value, vp, "press", Act::Press, e.press, r.uses);
            } else if (key == "hold") {
              ReadButtons(value, vp, "hold", Act::Hold, e.hold, r.uses);
            } else if (key == "release") {
              ReadButtons(value, vp, "release", Act::Release, e.release, r.uses);
            } else if (key == "screenshot") {
              const std::string s = Text(value, vp, name, "a screenshot name, e.g. courtyard_iso");
              CheckScreenshotName(s, vp);
              e.screenshot = s;
              r.screenshotPos = vp;
            } else if (key == "mode") {
              e.mode = Mode(value, vp, name);
              r.uses.push_back(ControlUse{kModeControl, Act::Set, vp, "mode"});
            } else {
              e.avoidance = Name(value, vp, name, AvoidanceNames());
              r.uses.push_back(ControlUse{kAvoidanceControl, Act::Set, vp, "avoidance"});
            }
          });
      if (!haveAt) {
        Fail(item.pos, label + " has no 'at'", "at: SECONDS in every event");
      }
      if (!haveAction) {
        Fail(item.pos, label + " sets nothing", "at least one of " + Join(kEventActions, ", "));
      }
      if (haveFor) {
        const TimelineEvent& e = r.event;
        if (!e.leftStick && !e.rightStick && !e.leftTrigger && !e.rightTrigger && e.hold.empty()) {
          Fail(r.forPos, label + ".for is given but the event holds nothing",
               "for only with left_stick, right_stick, left_trigger, right_trigger or hold "
               "(press lasts one frame, release and the game events have no length)");
        }
      }
      events_.push_back(std::move(r));
    }
  }

  /// The checks that need frame_rate and duration: range of `at`, time order, frames covered by
  /// `for`, one setting per control per frame, presses after an up frame, unique screenshots.
  void CheckTimeline(int frameRate, double duration) const {
    struct Last {
      std::int64_t frame = -1;  // frame of the latest setting
      int line = 0;
      std::int64_t start = 0, end = 0;  // buttons: the latest down/up span
      bool down = false;
    };
    std::array<Last, kNumControls> last{};
    std::map<std::string, int> screenshots;
    const double rate = frameRate;
    const EventRecord* previous = nullptr;
    for (const EventRecord& r : events_) {
      const TimelineEvent& e = r.event;
      const std::string at = Num(e.at) + " s";
      if (e.at < 0.0) {
        Fail(r.atPos, "the event at " + at + " is before the start of the script",
             "a time in [0, " + Num(duration) + "] (the script's duration)");
      }
      if (e.at > duration) {  // exact: frames are monotonic in at, so it lands by the last frame
        Fail(r.atPos,
             "the event at " + at + " is after the end of the script (duration " + Num(duration) +
                 " s)",
             "a time in [0, " + Num(duration) + "] (the script's duration)");
      }
      if (previous && e.at < previous->event.at) {
        Fail(r.atPos,
             "the event at " + at + " comes after the event at " + Num(previous->event.at) +
                 " s on line " + std::to_string(previous->event.line),
             "events in time order (each 'at' at least the one before)");
      }
      previous = &r;
      const std::int64_t frame = FirstFrameAtOrAfter(e.at, rate);
      std::int64_t end = std::numeric_limits<std::int64_t>::max();
      if (e.forSeconds) {
        end = FirstFrameAtOrAfter(e.at + *e.forSeconds, rate);
        if (end <= frame) {
          Fail(r.forPos,
               "for: " + Num(*e.forSeconds) + " s covers no frame at " + std::to_string(frameRate) +
                   " Hz",
               "a duration of at least one frame (" + Num(1.0 / rate) + " s)");
        }
      }
      for (const ControlUse& use : r.uses) {
        Last& l = last[static_cast<std::size_t>(use.control)];
        if (l.frame == frame) {
          Fail(use.pos,
               use.name + " sets the same control as line " + std::to_string(l.line) +
                   " on the same frame " + std::to_string(frame) +
                   " (t = " + Num(FrameTime(frame, rate)) + " s)",
               "one setting per control per frame (merge the events or move one later)");
        }
        if (use.act == Act::Press && l.down && l.start <= frame - 1 && frame - 1 < l.end) {
          Fail(use.pos,
               use.name + " on frame " + std::to_string(frame) +
                   " while the button is still down from line " + std::to_string(l.line),
               "the button up for at least one frame before a press (press later, or release "
               "it first)");
        }
        l.frame = frame;
        l.line = e.line;
        l.start = frame;
        switch (use.act) {
          case Act::Press:
            l.down = true, l.end = frame + 1;
            break;
          case Act::Hold:
            l.down = true, l.end = end;
            break;
          case Act::Release:
          case Act::Set:
            l.down = false, l.end = std::numeric_limits<std::int64_t>::max();
            break;
        }
      }
      if (e.screenshot) {
        const auto [it, inserted] = screenshots.emplace(*e.screenshot, e.line);
        if (!inserted) {
          Fail(r.screenshotPos,
               "duplicate screenshot name '" + *e.screenshot + "' (first on line " +
                   std::to_string(it->second) + ")",
               "a different name for every screenshot");
        }
      }
    }
  }

  std::string ResolveLevel(const std::string& level) const {
    const std::string expected = "a level file path relative to the script's folder";
    for (char c : level) {
      if (static_cast<unsigned char>(c) < 0x20) {
        Fail(levelPos_, "the level path contains a control character", expected);
      }
    }
    fs::path resolved = fs::path(level);
    if (resolved.is_relative()) {
      fs::path dir = fs::path(file_).parent_path();
      resolved = (dir.empty() ? resolved : dir / resolved).lexically_normal();
    }
    if (options_.checkLevelExists) {
      std::error_code ec;
      const fs::file_status status = fs::status(resolved, ec);
      if (ec || !fs::exists(status)) {
        std::error_code absError;
        const fs::path shown = fs::absolute(resolved, absError);
        Fail(levelPos_,
             "the level file '" + Shown(level, 200) + "' does not exist (looked for '" +
                 Shown((absError ? resolved : shown).string(), 300) + "')",
             expected);
      }
      if (fs::is_directory(status)) {
        Fail(levelPos_, "the level '" + Shown(level, 200) + "' is a folder, not a file", expected);
      }
    }
    return resolved.string();
  }

  const std::string& file_;
  const ScriptOptions& options_;
  std::vector<EventRecord> events_;
  Pos levelPos_;
};

}  // namespace

Script ParseScript(std::string_view text, const std::string& pathForMessages,
                   const ScriptOptions& options) {
  if (text.size() > kMaxScriptBytes) {
    throw ScriptError(pathForMessages, 1, 1,
                      "the script is " + std::to_string(text.size()) + " bytes long",
                      "at most " + std::to_string(kMaxScriptBytes) + " bytes (1 MiB)");
  }
  const YamlNode root = detail::ParseYamlTree(text, pathForMessages);
  return Loader(pathForMessages, options).Load(root);
}

Script LoadScript(const std::string& path, const ScriptOptions& options) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw ScriptError(path, 1, 1, "the script file does not exist",
                      "the path of a playthrough script (YAML)");
  }
  if (fs::is_directory(status)) {
    throw ScriptError(path, 1, 1, "the script path is a folder",
                      "the path of a playthrough script (YAML)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path, 1, 1, "the script file cannot be opened", "a readable file");
  std::string text(kMaxScriptBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScriptError(path, 1, 1, "the script file cannot be read", "a readable file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScriptBytes) {
    throw ScriptError(path, 1, 1, "the script is over 1 MiB long",
                      "at most " + std::to_string(kMaxScriptBytes) + " bytes (1 MiB)");
  }
  return ParseScript(text, path, options);
}

}  // namespace gamecam::game
