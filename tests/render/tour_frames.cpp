// TourFrames: the demo game subclassed to keep the Frames it would draw.
#include "tour_frames.h"

#include <gamecam/game/script.h>

#include "demo_game.h"
#include "frame_composer.h"
#include "level_assets.h"

namespace gamecam::render::testing {
namespace {

/// DemoGame with rendering off whose Draw() composes the frame at every size
/// instead, as FrameOutput::draw would, and keeps the sampled ones.
class RecordingGame : public game::DemoGame {
 public:
  RecordingGame(const game::Script& script, const game::PlayOptions& options,
                std::vector<game::FrameComposer>& composers, RecordedTour& tour,
                const TourSampling& sampling)
      : DemoGame(script, options), composers_(composers), tour_(tour), sampling_(sampling) {}

 protected:
  void Draw(const game::GameTime& gameTime) override {
    const game::FrameState s = frameState();  // what DemoGame::Draw draws
    const bool keep = sampled(gameTime.Frame);
    for (std::size_t i = 0; i < composers_.size(); ++i) {
      composers_[i].record(s);  // the director's trail, every frame
      if (!keep) continue;
      Frame withOverlay = composers_[i].compose(s);
      Frame plain = withOverlay;
      plain.hud = Hud{};
      plain.director = DirectorView{};
      tour_.sizes[i].scene.push_back(std::move(plain));
      tour_.sizes[i].overlay.push_back(std::move(withOverlay));
    }
  }

 private:
  bool sampled(std::int64_t frame) const {
    const std::int64_t total = tour_.playthroughFrames;
    for (int k = 0; k < sampling_.segments; ++k) {
      const std::int64_t first = total * k / sampling_.segments;
      if (frame >= first && frame < first + sampling_.segmentLength) return true;
    }
    return false;
  }

  std::vector<game::FrameComposer>& composers_;
  RecordedTour& tour_;
  TourSampling sampling_;
};

}  // namespace

RecordedTour recordTour(const std::string& script, const std::vector<std::pair<int, int>>& sizes,
                        const TourSampling& sampling) {
  const game::Script s = game::LoadScript(script);
  RecordedTour tour;
  tour.script = script;
  tour.frameRate = s.frameRate;
  tour.playthroughFrames = static_cast<int>(s.frameCount());
  tour.level = game::loadLevelFile(s.level, s.levelUpAxis == game::UpAxis::Z,
                                   static_cast<float>(s.levelScale));
  std::vector<game::FrameComposer> composers;
  for (const auto& [w, h] : sizes) {
    game::FrameComposerOptions fo;  // as FrameOutput composes with --overlay
    fo.width = w;
    fo.height = h;
    fo.frameRate = s.frameRate;
    fo.overlay = true;
    fo.directorEvery = sampling.directorEvery;
    composers.emplace_back(tour.level, fo);
    TourFrames frames;
    frames.width = w;
    frames.height = h;
    tour.sizes.push_back(std::move(frames));
  }
  game::PlayOptions options;
  options.script = script;
  options.render = false;
  options.quiet = true;
  RecordingGame game(s, options, composers, tour, sampling);
  game.Run();
  return tour;
}

}  // namespace gamecam::render::testing
