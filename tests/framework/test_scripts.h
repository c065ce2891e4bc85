// Test helpers: scripts from inline YAML, temporary folders with a placeholder level file.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gamecam/game/script.h>

namespace gamecam::game::testing {

/// A script whose timeline is `timeline` (YAML list items, one per line), not touching disk.
inline Script ScriptWithTimeline(const std::string& timeline, int frameRate = 60,
                                 double duration = 10.0) {
  const std::string text = "level: level.glb\nframe_rate: " + std::to_string(frameRate) +
                           "\nduration: " + std::to_string(duration) + "\ntimeline:\n" + timeline;
  ScriptOptions options;
  options.checkLevelExists = false;
  return ParseScript(text, "inline.yaml", options);
}

/// A fresh folder under the system temp folder, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("gamecam_framework_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// Writes `text` to `name` (folders created) and returns the full path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace gamecam::game::testing
