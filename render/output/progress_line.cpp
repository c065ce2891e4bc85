// ProgressLine: frame / fps / ETA on one self-overwriting terminal line.
#include <algorithm>
#include <cmath>
#include <unistd.h>

#include <gamecam/render/progress_line.h>

namespace gamecam::render {
namespace {

std::string formatDuration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 359999.0) return "--:--";
  const long total = std::lround(seconds);
  char buffer[32];
  if (total >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                  total % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", total / 60, total % 60);
  }
  return buffer;
}

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

}  // namespace

ProgressLine::ProgressLine(int totalFrames, ProgressMode mode, std::FILE* stream)
    : stream_(stream), total_(totalFrames) {
  enabled_ =
      stream_ != nullptr && (mode == ProgressMode::Always ||
                             (mode == ProgressMode::Auto && ::isatty(::fileno(stream_)) == 1));
  start_ = std::chrono::steady_clock::now();
  lastDraw_ = start_ - kRedrawInterval;
}

ProgressLine::~ProgressLine() { finish(); }

std::string ProgressLine::format(int framesDone, int totalFrames, double elapsedSeconds) {
  char buffer[160];
  std::string text = "frame " + std::to_string(framesDone);
  if (totalFrames > 0) text += "/" + std::to_string(totalFrames);
  if (elapsedSeconds > 1e-3 && framesDone > 0) {
    const double fps = framesDone / elapsedSeconds;
    std::snprintf(buffer, sizeof buffer, "  %.1f fps", fps);
    text += buffer;
    if (totalFrames > 0) {
      const double remaining = std::max(0, totalFrames - framesDone) / fps;
      text += "  ETA " + formatDuration(remaining);
    }
  } else {
    text += "  -- fps";
  }
  return text;
}

void ProgressLine::draw(int framesDone) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string text = format(framesDone, total_, elapsed);
  if (finished_) {
    // Replace the ETA with the total time on the last line.
    const auto eta = text.find("  ETA ");
    if (eta != std::string::npos) text.erase(eta);
    text += "  done in " + formatDuration(elapsed);
  }
  const std::size_t width = text.size();
  if (width < lastWidth_) text.append(lastWidth_ - width, ' ');  // erase leftovers
  lastWidth_ = width;
  std::fprintf(stream_, "\r%s", text.c_str());
  std::fflush(stream_);
  drawn_ = true;
  lastDraw_ = now;
}

void ProgressLine::update(int framesDone) {
  last_ = framesDone;
  if (!enabled_ || finished_) return;
  if (std::chrono::steady_clock::now() - lastDraw_ < kRedrawInterval) return;
  draw(framesDone);
}

void ProgressLine::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  draw(last_);
  std::fputc('\n', stream_);
  std::fflush(stream_);
}

}  // namespace gamecam::render
