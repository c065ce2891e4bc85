// The side-by-side comparison: N DemoGames in lockstep, one renderer, one split screen.
#include "compare_play.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/gamepad.h>
#include <gamecam/game/script.h>
#include <gamecam/game/script_events.h>
#include <gamecam/render/atomic_file.h>
#include <gamecam/render/backend.h>
#include <gamecam/render/frame_sequence.h>
#include <gamecam/render/interrupt.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/progress_line.h>
#include <gamecam/render/renderer.h>
#include <gamecam/render/video_writer.h>

#include "demo_game.h"
#include "frame_composer.h"
#include "shot_times.h"
#include "split_screen.h"

namespace gamecam::game {

namespace {

namespace fs = std::filesystem;

/// A DemoGame driven frame by frame from outside instead of by Run(), so several games
/// advance in lockstep. step() does what one iteration of Game::Run does after the pad
/// source has been advanced: Update, then Draw (which draws nothing: rendering is off).
class LockstepGame : public DemoGame {
 public:
  using DemoGame::DemoGame;
  void start() {
    Initialize();
    LoadContent();
  }
  void step(const GameTime& time) {
    Update(time);
    Draw(time);
  }
};

std::string exampleList() { return "e.g. --compare none,ray,smart"; }

std::string joinNames(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ",") + n;
  return list;
}

// Throws std::invalid_argument unless `names` (as written in `list`) are 2 to 4
// different strategy names.
void checkStrategies(const std::vector<std::string>& names, const std::string& list) {
  const std::string head = "--compare " + list + ": ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) {
      throw std::invalid_argument(head +
                                  "an empty name; separate the strategies by single "
                                  "commas, " +
                                  exampleList());
    }
    if (!IsAvoidanceName(names[i])) {
      throw std::invalid_argument(head + "unknown strategy '" + names[i] + "'; use names from " +
                                  AvoidanceNameList() + ", " + exampleList());
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names[j] == names[i]) {
        throw std::invalid_argument(head + "'" + names[i] +
                                    "' is listed twice; list each strategy once");
      }
    }
  }
  if (names.size() < std::size_t(kMinTiles) || names.size() > std::size_t(kMaxTiles)) {
    throw std::invalid_argument(
        head + std::to_string(names.size()) + " strategies; a split screen compares " +
        std::to_string(kMinTiles) + " to " + std::to_string(kMaxTiles) + ", " + exampleList());
  }
}

}  // namespace

std::vector<std::string> parseStrategyList(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    names.push_back(list.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  checkStrategies(names, list);
  return names;
}

std::string defaultCompareOutDir(const std::string& scriptPath) {
  return (fs::path(defaultOutDir(scriptPath)) / "compare").string();
}

Eigen::Vector3f strategyColor(const std::string& strategy) {
  if (strategy == "none") return {1.0f, 0.18f, 0.12f};      // red
  if (strategy == "ray") return {1.0f, 0.75f, 0.05f};       // amber
  if (strategy == "sphere") return {0.15f, 0.75f, 1.0f};    // sky blue
  if (strategy == "ray+sphere") return {0.8f, 0.3f, 1.0f};  // violet
  if (strategy == "smart") return {0.25f, 1.0f, 0.3f};      // green
  return {1.0f, 1.0f, 1.0f};
}

CompareResult comparePlay(const PlayOptions& given, const std::vector<std::string>& strategies) {
  const auto wallStart = std::chrono::steady_clock::now();
  checkStrategies(strategies, joinNames(strategies));
  PlayOptions options = given;
  if (options.pixelCheck) {
    throw std::invalid_argument(
        "--pixel-check does not combine with --compare; run --avoidance NAME --pixel-check "
        "once per strategy");
  }
  const Script script = LoadScript(options.script);
  const std::vector<TimedShot> timedShots = scheduleShots(options.shotsAt, script);
  if (options.outDir.empty()) options.outDir = defaultCompareOutDir(options.script);
  const Eigen::Vector2i size = options.size.value_or(script.resolution);
  std::vector<Eigen::Vector3f> colors;
  for (const std::string& s : strategies) colors.push_back(strategyColor(s));
  SplitScreen screen(strategies, colors, size.x(), size.y());
  CompareResult result;
  result.outDir = options.outDir;
  result.strategies = strategies;
  result.width = size.x();
  result.height = size.y();
  for (const std::string& s : strategies) {
    const fs::path dir = fs::path(options.outDir) / s;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      throw std::runtime_error("cannot create the output folder '" + dir.string() +
                               "': " + ec.message());
    }
  }

  // The games: each exactly a `--avoidance <s> --no-render` run (same size, so the same
  // camera aspect and near-plane sphere), silent; this function draws and reports.
  std::vector<std::unique_ptr<LockstepGame>> games;
  for (const std::string& s : strategies) {
    PlayOptions o = options;
    o.avoidance = s;
    o.render = false;
    o.video.clear();
    o.framesDir.clear();
    o.quiet = true;
    o.profile = false;
    o.outDir = (fs::path(options.outDir) / s).string();
    games.push_back(std::make_unique<LockstepGame>(script, o));
  }
  // Every game installs its own SimulatedPad of the same script; the pad is a pure
  // function of the frame, so whichever is installed last serves them all alike.
  for (auto& g : games) g->start();

  // One renderer at tile size draws every game's frame; the composers keep each one's trail.
  const render::SceneData& scene = games.front()->scene();  // loaded by every game alike
  std::unique_ptr<render::Backend> backend =
      render::createBackend(options.backend, screen.tileWidth(), screen.tileHeight());
  result.backendName = backend->name();
  result.glRenderer = backend->glRenderer();
  auto renderer = std::make_unique<render::Renderer>(*backend);
  renderer->upload(scene);
  std::vector<FrameComposer> composers;
  for (std::size_t i = 0; i < games.size(); ++i) {
    FrameComposerOptions co;
    co.width = screen.tileWidth();
    co.height = screen.tileHeight();
    co.frameRate = script.frameRate;
    co.overlay = true;     // the director's view and the occluded flag are the point
    co.directorEvery = 1;  // one renderer draws every game's picture: none is kept for the next
    co.hudDetails = options.overlay;
    // two short lines: about twice the size a single picture of this height has (2 in
    // 360-pixel tiles, 1 below 270)
    if (!options.overlay) co.hudScale = std::max(1, (screen.tileHeight() + 90) / 180);
    composers.emplace_back(scene, co);
  }
  std::unique_ptr<render::VideoWriter> video;
  if (!options.video.empty()) {
    render::VideoSettings vs;
    vs.width = size.x();
    vs.height = size.y();
    vs.framesPerSecond = script.frameRate;
    video = std::make_unique<render::VideoWriter>(options.video, vs);
  }
  std::unique_ptr<render::FrameSequence> frames;
  if (!options.framesDir.empty()) {
    frames = std::make_unique<render::FrameSequence>(options.framesDir);
    result.framesDir = options.framesDir;
  }
  const ScriptEvents events(script);
  const std::string scriptName = fs::path(options.script).stem().string();
  render::ProgressLine progress(
      static_cast<int>(script.frameCount()),
      options.quiet ? render::ProgressMode::Never : render::ProgressMode::Auto);

  // The loop of Game::Run, once for all games: advance the pad, update every game, draw.
  GameTime time;
  time.ElapsedGameTime = games.front()->TargetElapsedTime();
  render::Image tile;
  std::vector<FrameState> states(games.size());
  for (std::int64_t frame = 0; !games.front()->IsExiting(); ++frame) {
    time.Frame = frame;
    time.TotalGameTime = FrameTime(frame, games.front()->FrameRate());
    GamePad::BeginFrame(frame);
    for (std::size_t i = 0; i < games.size(); ++i) {
      games[i]->step(time);
      states[i] = games[i]->frameState();
      composers[i].record(states[i]);
    }
    std::vector<std::string> shots;
    for (const ScriptEvent& e : events.dueAt(frame)) {
      if (e.kind == ScriptEvent::Kind::Screenshot) {
        shots.push_back((fs::path(options.outDir) / (e.name + ".png")).string());
      }
    }
    for (const TimedShot& t : timedShots) {
      if (t.frame == frame) {
        shots.push_back((fs::path(options.outDir) / (t.name + ".png")).string());
      }
    }
    if (video || frames || !shots.empty()) {
      for (std::size_t i = 0; i < games.size(); ++i) {
        renderer->render(composers[i].compose(states[i]), tile);
        screen.place(static_cast<int>(i), tile);
      }
      char clock[32];
      std::snprintf(clock, sizeof(clock), "t %.2f s", time.TotalGameTime);
      screen.setCaption({scriptName, clock});
      if (video) video->addFrame(screen.image());
      if (frames) frames->addFrame(screen.image());
      for (const std::string& path : shots) render::writePng(path, screen.image());
      result.screenshots.insert(result.screenshots.end(), shots.begin(), shots.end());
    }
    progress.update(static_cast<int>(frame + 1));
  }
  progress.finish();
  result.interruptedBy = render::interruptSignal();  // the games stopped with this frame
  if (video) {
    try {
      video->finish();
      result.videoPath = video->path();
    } catch (const std::runtime_error& e) {
      if (result.interruptedBy == 0) throw;
      result.videoLost = e.what();  // the writer removed its temporary file
    }
  }
  renderer.reset();  // its GL objects go before the context
  backend.reset();

  // Per strategy, what play() writes for it.
  const double wallTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  for (std::size_t i = 0; i < games.size(); ++i) {
    const LockstepGame& g = *games[i];
    PlayResult r;
    r.outDir = (fs::path(options.outDir) / strategies[i]).string();
    r.backendName = result.backendName;
    r.glRenderer = result.glRenderer;
    r.interruptedBy = result.interruptedBy;
    r.framesPlanned = static_cast<int>(script.frameCount());
    r.videoLost = result.videoLost;
    writeRunRecord(g, options.script, script, wallTime, r);
    result.plays.push_back(std::move(r));
  }
  return result;
}

}  // namespace gamecam::game
