// The demo game's pictures: rendering composed frames, screenshots, video, sequence.
#include "frame_output.h"

#include <gamecam/render/backend.h>
#include <gamecam/render/frame_sequence.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>
#include <gamecam/render/video_writer.h>

#include "segment.h"

namespace gamecam::game {

namespace {

FrameComposerOptions composerOptions(const FrameOutputOptions& o) {
  FrameComposerOptions c;
  c.width = o.width;
  c.height = o.height;
  c.frameRate = o.frameRate;
  c.overlay = o.overlay;
  c.trailSeconds = o.trailSeconds;
  return c;
}

}  // namespace

FrameOutput::FrameOutput(const render::SceneData& scene, const FrameOutputOptions& options)
    : options_(options), composer_(scene, composerOptions(options)) {
  backend_ = render::createBackend(options.backend, options.width, options.height);
  backendName_ = backend_->name();
  glRenderer_ = backend_->glRenderer();
  glVersion_ = backend_->glVersion();
  renderer_ = std::make_unique<render::Renderer>(*backend_);
  renderer_->upload(scene);
  if (!options.video.empty()) {
    render::VideoSettings vs;
    vs.width = options.width;
    vs.height = options.height;
    vs.framesPerSecond = options.frameRate;
    vs.keyframeInterval = keyframeInterval(options.frameRate);  // segments cut on key frames
    video_ = std::make_unique<render::VideoWriter>(options.video, vs);
  }
  if (!options.framesDir.empty()) {
    frames_ = std::make_unique<render::FrameSequence>(options.framesDir);
    frames_->startAt(options.firstFrameIndex);
  }
}

FrameOutput::~FrameOutput() {
  video_.reset();  // abandons an unfinished video
  renderer_.reset();
  backend_.reset();
}

const std::string& FrameOutput::videoPath() const {
  static const std::string none;
  return video_ ? video_->path() : none;
}

bool FrameOutput::drawsEveryFrame() const { return video_ || frames_; }

void FrameOutput::record(const FrameState& s) { composer_.record(s); }

render::Frame FrameOutput::compose(const FrameState& s) const { return composer_.compose(s); }

void FrameOutput::draw(const FrameState& s, const std::vector<std::string>& screenshots) {
  render::Frame frame = compose(s);
  // A screenshot shows its own moment in the director's picture too (and is the same picture
  // whether or not the frames before it were drawn).
  if (!screenshots.empty()) frame.director.redraw = true;
  renderer_->render(frame, image_);
  if (frames_) frames_->addFrame(image_);
  for (const std::string& path : screenshots) render::writePng(path, image_);
  // Last: the video takes the pixels (converted off this thread) and leaves a spare buffer.
  if (video_) video_->takeFrame(image_);
}

render::PlayerCoverage FrameOutput::playerCoverage(const FrameState& s, render::Image* mask) {
  return renderer_->playerCoverage(compose(s), mask);
}

void FrameOutput::finish() {
  if (video_) video_->finish();
}

}  // namespace gamecam::game
