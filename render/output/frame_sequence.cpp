// FrameSequence: numbered PNG frames in a folder.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <gamecam/render/frame_sequence.h>

namespace gamecam::render {
namespace {

bool isFrameFileName(const std::string& name) {
  // frame_ + at least 5 digits + .png
  if (name.size() < 15 || name.compare(0, 6, "frame_") != 0) return false;
  if (name.compare(name.size() - 4, 4, ".png") != 0) return false;
  for (std::size_t i = 6; i < name.size() - 4; ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return true;
}

}  // namespace

FrameSequence::FrameSequence(std::string folder, const PngWriteOptions& options)
    : folder_(std::move(folder)), options_(options) {
  namespace fs = std::filesystem;
  if (folder_.empty()) throw std::invalid_argument("FrameSequence: empty folder");
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_)) {
    throw std::runtime_error("cannot write frames into '" + folder_ + "': " +
                             (ec ? "cannot create the folder (" + ec.message() + ")"
                                 : std::string("it exists and is not a folder")));
  }
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const std::string name = entry.path().filename().string();
    if (isFrameFileName(name) && entry.is_regular_file()) fs::remove(entry.path(), ec);
  }
}

std::string FrameSequence::framePath(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return folder_ + (folder_.back() == '/' ? "" : "/") + name;
}

std::string FrameSequence::addFrame(const Image& frame) {
  std::string path = framePath(first_ + count_);
  writePng(path, frame, options_);
  ++count_;
  return path;
}

}  // namespace gamecam::render
