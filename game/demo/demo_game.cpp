// The demo game: pad -> player -> camera -> queries -> ground truth -> telemetry.
#include "demo_game.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/gamepad.h>
#include <gamecam/game/simulated_pad.h>
#include <gamecam/render/atomic_file.h>
#include <gamecam/render/interrupt.h>
#include <gamecam/render/progress_line.h>

#include "ground_height.h"
#include "ground_truth.h"
#include "level_assets.h"
#include "pixel_check.h"
#include "segment_record.h"
#include "view_distances.h"

namespace gamecam::game {

namespace {

CamMode toCamMode(CameraMode m) {
  switch (m) {
    case CameraMode::FirstPerson:
      return CamMode::FirstPerson;
    case CameraMode::ThirdPerson:
      return CamMode::ThirdPerson;
    case CameraMode::Isometric:
      return CamMode::Isometric;
  }
  return CamMode::ThirdPerson;
}

// Y cycles first person -> third person -> isometric -> first person.
CamMode nextMode(CamMode m) {
  switch (m) {
    case CamMode::FirstPerson:
      return CamMode::ThirdPerson;
    case CamMode::ThirdPerson:
      return CamMode::Isometric;
    case CamMode::Isometric:
      return CamMode::FirstPerson;
  }
  return CamMode::ThirdPerson;
}

/// The demo's first-person eye: 0.45 m above the focus point (1.2 m above the feet),
/// i.e. 1.65 m above the ground. Scripts may override it with camera.fpc_offset.
const Eigen::Vector3f kDemoFpcOffset(0.0f, 0.45f, 0.0f);

using Clock = std::chrono::steady_clock;

// Adds the time since `since` to `into` when profiling, and restarts the clock.
struct Stopwatch {
  bool on;
  Clock::time_point t = on ? Clock::now() : Clock::time_point{};
  void lap(double& into) {
    if (!on) return;
    const Clock::time_point now = Clock::now();
    into += std::chrono::duration<double>(now - t).count();
    t = now;
  }
  void restart() {
    if (on) t = Clock::now();
  }
};

}  // namespace

const char* modeName(CamMode mode) {
  switch (mode) {
    case CamMode::FirstPerson:
      return "first_person";
    case CamMode::ThirdPerson:
      return "third_person";
    case CamMode::Isometric:
      return "isometric";
  }
  return "third_person";
}

DemoGame::DemoGame(const Script& script, const PlayOptions& options)
    : script_(script),
      options_(options),
      events_(script),
      timedShots_(scheduleShots(options.shotsAt, script)) {
  SetFrameRate(script.frameRate);
  frames_.end = script.frameCount();
  if (options.segment) {
    frames_ =
        segmentFrames(*options.segment, script.frameCount(), keyframeInterval(script.frameRate));
  }
}

DemoGame::~DemoGame() { GamePad::SetSource(nullptr); }

void DemoGame::Initialize() {
  const ScriptCamera& c = script_.camera;
  const Eigen::Vector2i res = options_.size.value_or(script_.resolution);
  camera_.initialize(float(res.x()) / float(res.y()), 50.0f);
  camera_.setFpcOffset(kDemoFpcOffset);
  if (c.mode) camera_.setMode(toCamMode(*c.mode));
  if (c.tpcAngle) camera_.setTpcAngle(*c.tpcAngle);
  if (c.tpcDistance) camera_.setTpcDistance(*c.tpcDistance);
  if (c.icDistance) camera_.setIcDistance(*c.icDistance);
  if (c.icLookDir) camera_.setIcLookDir(*c.icLookDir);
  if (c.fpcOffset) camera_.setFpcOffset(*c.fpcOffset);
  setAvoidance(options_.avoidance.value_or(c.avoidance.value_or("smart")));
  nearRadius_ =
      nearPlaneSphereRadius(camera_.settings().nearPlane, 50.0f, float(res.x()) / float(res.y()));
  GamePad::SetSource(std::make_shared<SimulatedPad>(script_));
  rows_.reserve(static_cast<std::size_t>(script_.frameCount()));
}

void DemoGame::LoadContent() {
  const Clock::time_point start = Clock::now();
  // Without rendering no texture is read (nothing would draw it); --strict-assets or the
  // script's strict_assets turns a texture that cannot be used into an error.
  const TextureLoading textures = !options_.render ? TextureLoading::Skip
                                  : options_.strictAssets || script_.strictAssets
                                      ? TextureLoading::Strict
                                      : TextureLoading::Lenient;
  const bool quiet = options_.quiet;
  scene_ = loadLevelFile(script_.level, script_.levelUpAxis == UpAxis::Z,
                         static_cast<float>(script_.levelScale), textures,
                         [quiet](const std::string& message) {
                           if (!quiet) std::fprintf(stderr, "warning: %s\n", message.c_str());
                         });
  // a kilometre-scale level pushes the far plane out to its size (viewDistancesFor)
  CameraSettings settings = camera_.settings();
  settings.farPlane = viewDistancesFor(scene_).farPlane;
  camera_.setSettings(settings);
  // level_ground: a solid ground where the ground disc is drawn, for a model with no floor
  world_ = std::make_unique<CollisionWorld>(
      scene_, script_.levelGround ? std::optional<float>(groundHeightUnder(scene_)) : std::nullopt);
  player_ = std::make_unique<PlayerController>(world_->bulletWorld(), PlayerSettings{},
                                               script_.player.position, script_.player.yawDeg);
  queries_ = std::make_unique<bullet::CameraQueries>(world_->bulletWorld());
  loadSeconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  if (options_.render) {
    FrameOutputOptions fo;
    const Eigen::Vector2i res = options_.size.value_or(script_.resolution);
    fo.width = res.x();
    fo.height = res.y();
    fo.frameRate = script_.frameRate;
    fo.backend = options_.backend;
    fo.overlay = options_.overlay;
    fo.video = options_.video;
    fo.framesDir = options_.framesDir;
    fo.firstFrameIndex = static_cast<int>(frames_.first);
    output_ = std::make_unique<FrameOutput>(scene_, fo);
  }
  // frame, fps, ETA on stderr when it is a terminal; --quiet silences it
  progress_ = std::make_unique<render::ProgressLine>(
      static_cast<int>(script_.frameCount()),
      options_.quiet ? render::ProgressMode::Never : render::ProgressMode::Auto);
}

void DemoGame::setAvoidance(const std::string& name) {
  avoidance_ = name;
  camera_.setAvoidance(cameraAvoidance(name));
}

bool DemoGame::pressed(const GamePadState& now, Buttons button) const {
  return now.IsButtonDown(button) && !previousPad_.IsButtonDown(button);
}

void DemoGame::Update(const GameTime& gameTime) {
  const float dt = static_cast<float>(gameTime.ElapsedGameTime);
  Stopwatch clock{options_.profile};
  Stopwatch whole{options_.profile};
  const GamePadState pad = GamePad::GetState(PlayerIndex::One);

  // The pad's own camera and strategy buttons, then what the script's code does.
  if (pressed(pad, Buttons::Y)) camera_.setMode(nextMode(camera_.mode()));
  if (pressed(pad, Buttons::X)) setAvoidance(std::string(NextAvoidance(avoidance_)));
  screenshotsDue_.clear();
  for (const ScriptEvent& e : events_.dueAt(gameTime.Frame)) {
    switch (e.kind) {
      case ScriptEvent::Kind::Mode:
        camera_.setMode(toCamMode(e.mode));
        break;
      case ScriptEvent::Kind::Avoidance:
        setAvoidance(e.name);
        break;
      case ScriptEvent::Kind::Screenshot:
        screenshotsDue_.push_back(e.name);
        break;
    }
  }
  for (const TimedShot& shot : timedShots_) {
    if (shot.frame == gameTime.Frame) screenshotsDue_.push_back(shot.name);
  }
  previousPad_ = pad;

  // The player: left stick walks, right stick x turns; right stick y looks only in
  // first person (in third person it is the camera's angle).
  PlayerInput input;
  input.move = pad.ThumbSticks.Left;
  input.turn = pad.ThumbSticks.Right.x();
  input.look = camera_.mode() == CamMode::FirstPerson ? pad.ThumbSticks.Right.y() : 0.0f;
  input.jump = pad.IsButtonDown(Buttons::A);
  clock.restart();  // pad and script events count only in the total
  player_->update(dt, input);
  clock.lap(timings_.player);

  // The camera, then the game's answers to its queries for the next update.
  PadInput camPad;
  camPad.leftStick = pad.ThumbSticks.Left;
  camPad.rightStick = pad.ThumbSticks.Right;
  camPad.dpadUp = pad.DPad.Up == ButtonState::Pressed;
  camPad.dpadDown = pad.DPad.Down == ButtonState::Pressed;
  camPad.dpadLeft = pad.DPad.Left == ButtonState::Pressed;
  camPad.dpadRight = pad.DPad.Right == ButtonState::Pressed;
  const Eigen::Vector3f focus = player_->focusPoint();
  if (!camera_.initialized()) settleCamera(focus, player_->orientation(), dt);
  camera_.update(dt, focus, player_->orientation(), camPad);
  clock.lap(timings_.camera);
  bullet::QueryReport report;
  queries_->answerRay(camera_, report);
  clock.lap(timings_.ray);
  queries_->answerSweeps(camera_, report);
  queries_->answerMotion(camera_, report);
  queries_->answerProbes(camera_, report);
  clock.lap(timings_.sweeps);
  queries_->answerSphere(camera_, report);
  clock.lap(timings_.sphere);

  // Ground truth against the level itself.
  const CameraPose pose = camera_.pose();
  const GroundTruth truth = measureGroundTruth(*world_, shotView(), shotSubject(focus));
  clock.lap(timings_.groundTruth);

  TelemetryRow row;
  row.frame = static_cast<int>(gameTime.Frame);
  row.time = gameTime.TotalGameTime;
  row.mode = modeName(camera_.mode());
  row.avoidance = avoidance_;
  row.player = player_->feetPosition();
  row.playerYaw = player_->yawDeg();
  row.focus = focus;
  row.camera = pose.position;
  row.cameraYaw = pose.yawDeg;
  row.cameraPitch = pose.pitchDeg;
  row.desired = camera_.desiredPose().position;
  row.occluded = truth.occluded;
  row.penetration = truth.penetration;
  row.tpcAngle = camera_.tpcAngle();
  row.tpcDistance = camera_.tpcDistance();
  row.rayHit = report.rayHit;
  row.sphereContacts = report.sphereContacts;
  row.seenFraction = truth.shot.seenFraction;
  row.screenHeight = truth.shot.screenHeight;
  row.badShot = truth.shot.bad();
  row.shotFaults = truth.shot.faults;
  const ViewpointStatus view = camera_.viewpointStatus();
  row.viewYaw = view.active ? view.yawOffsetDeg : 0.0f;
  row.viewElevation = view.active ? view.elevationOffsetDeg : 0.0f;
  const float limit = camera_.lineOfSightLimit();
  row.losLimit = std::isfinite(limit) ? limit : -1.0f;
  rows_.push_back(row);
  whole.lap(timings_.total);
  progress_->update(static_cast<int>(gameTime.Frame + 1));

  // A SIGINT / SIGTERM (render::InterruptHandling) ends the run with this frame.
  if (gameTime.Frame + 1 >= frames_.end || render::interruptSignal() != 0) Exit();
}

void DemoGame::settleCamera(const Eigen::Vector3f& focus, const Eigen::Vector3f& orientation,
                            float dt) {
  // Before the first frame the camera runs kSettleSeconds against the spawn, its queries
  // answered, and is then cut to where that took it: the first picture already avoids what the
  // player spawns next to, instead of starting inside it.
  const int updates = static_cast<int>(std::ceil(kSettleSeconds / dt));
  for (int i = 0; i < updates; ++i) {
    camera_.update(dt, focus, orientation, PadInput{});
    queries_->answer(camera_);
  }
  camera_.snapToDesired();
  queries_->reset();
}

ShotView DemoGame::shotView() const {
  ShotView v;
  v.eye = camera_.pose().position;
  v.view = camera_.viewMatrix();
  v.projection = camera_.projectionMatrix();
  return v;
}

ShotSubject DemoGame::shotSubject(const Eigen::Vector3f& focus) const {
  ShotSubject s;
  s.capsule.feet = player_->feetPosition();
  s.capsule.radius = player_->settings().radius;
  s.capsule.height = player_->settings().height;
  s.focus = focus;
  s.nearRadius = nearRadius_;
  s.mode = camera_.mode();
  s.tpcDistance = camera_.tpcDistance();
  s.tpcAngleDeg = camera_.tpcAngle();
  return s;
}

FrameState DemoGame::frameState() const {
  const TelemetryRow& row = rows_.back();
  FrameState s;
  s.time = row.time;
  s.frame = row.frame;
  s.camera = &camera_;
  s.playerFeet = row.player;
  s.focus = row.focus;
  s.playerYaw = row.playerYaw;
  s.playerRadius = player_->settings().radius;
  s.playerHeight = player_->settings().height;
  s.nearRadius = nearRadius_;
  s.avoidance = avoidance_;
  s.occluded = row.occluded;
  s.penetration = row.penetration;
  s.rayHit = row.rayHit;
  s.seenFraction = row.seenFraction;
  s.screenHeight = row.screenHeight;
  s.shotJudged = row.mode != "first_person";
  s.shotFaults = row.shotFaults;
  return s;
}

void DemoGame::Draw(const GameTime& gameTime) {
  if (!output_) return;
  const FrameState s = frameState();
  output_->record(s);  // the trail, also before a segment: its first picture shows the same
  if (gameTime.Frame < frames_.first) return;
  if (options_.pixelCheck) {
    rows_.back().pixelSeenFraction = float(output_->playerCoverage(s).fraction());
  }
  if (!output_->drawsEveryFrame() && screenshotsDue_.empty()) return;
  std::vector<std::string> paths;
  for (const std::string& name : screenshotsDue_) {
    paths.push_back((std::filesystem::path(options_.outDir) / (name + ".png")).string());
  }
  output_->draw(s, paths);
  screenshots_.insert(screenshots_.end(), paths.begin(), paths.end());
}

std::string interruptedComment(const PlayResult& r, std::size_t framesPlayed) {
  return "# interrupted by " + render::signalName(r.interruptedBy) + ": frames " +
         std::to_string(framesPlayed) + " of " + std::to_string(r.framesPlanned) + " played";
}

render::Json interruptedJson(const PlayResult& r, const std::vector<TelemetryRow>& rows) {
  return {{"signal", render::signalName(r.interruptedBy)},
          {"frames_played", rows.size()},
          {"frames_planned", r.framesPlanned},
          {"video_removed", !r.videoLost.empty()}};
}

std::string defaultOutDir(const std::string& scriptPath) {
  return (std::filesystem::path("out") / std::filesystem::path(scriptPath).stem()).string();
}

void finishVideo(FrameOutput& out, PlayResult& result) {
  try {
    out.finish();
    if (!out.videoPath().empty()) result.videoPath = out.videoPath();
  } catch (const std::runtime_error& e) {
    if (result.interruptedBy == 0) throw;
    result.videoLost = e.what();  // the writer removed its temporary file
  }
}

PlayResult play(const PlayOptions& given) {
  PlayOptions options = given;
  const auto wallStart = std::chrono::steady_clock::now();
  const Script script = LoadScript(options.script);
  if (options.outDir.empty()) {
    options.outDir = options.segment ? defaultSegmentOutDir(options.script, *options.segment)
                                     : defaultOutDir(options.script);
  }
  if (options.segment) checkSegmentOptions(options, script);
  if (options.pixelCheck && !options.render) {
    throw std::invalid_argument("--pixel-check counts rendered pixels; drop --no-render");
  }
  scheduleShots(options.shotsAt, script);  // throws for a bad time before anything is written
  if (options.avoidance && !IsAvoidanceName(*options.avoidance)) {
    throw std::invalid_argument("--avoidance " + *options.avoidance + ": unknown strategy; use " +
                                AvoidanceNameList());
  }
  std::error_code ec;
  std::filesystem::create_directories(options.outDir, ec);
  if (ec) {
    throw std::runtime_error("cannot create the output folder '" + options.outDir +
                             "': " + ec.message());
  }
  DemoGame game(script, options);
  game.Run();
  game.finishProgress();

  PlayResult result;
  result.outDir = options.outDir;
  result.interruptedBy = render::interruptSignal();
  result.framesPlanned = static_cast<int>(game.endFrame() - game.firstFrame());  // a segment's
  if (FrameOutput* out = game.output()) {
    finishVideo(*out, result);
    result.backendName = out->backendName();
    result.glRenderer = out->glRenderer();
    result.glVersion = out->glVersion();
  }
  result.screenshots = game.screenshots();
  result.timings = game.timings();
  result.loadSeconds = game.loadSeconds();
  const double wallTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  writeRunRecord(game, options.script, script, wallTime, result);
  if (options.segment) writeSegmentRecord(game, options, script, result, wallTime);
  return result;
}

std::vector<std::pair<std::string, std::string>> runRecordFields(const DemoGame& game,
                                                                 const std::string& scriptPath,
                                                                 const Script& script,
                                                                 const PlayResult& result) {
  return {{"script", scriptPath},
          {"level", script.level},
          {"avoidance", game.avoidance()},
          {"backend", result.backendName.empty() ? "none" : result.backendName}};
}

void writeRunRecord(const DemoGame& game, const std::string& scriptPath, const Script& script,
                    double wallTime, PlayResult& result) {
  const bool pixels = game.pixelCheck();
  const std::vector<TelemetryRow>& all = game.telemetry();
  const std::vector<TelemetryRow> rows(
      all.begin() + std::min<std::ptrdiff_t>(std::ptrdiff_t(all.size()), game.firstFrame()),
      all.end());
  std::string csv = telemetryHeader(pixels) + "\n";
  for (const TelemetryRow& r : rows) csv += telemetryLine(r, pixels) + "\n";
  if (result.interruptedBy != 0) csv += interruptedComment(result, rows.size()) + "\n";
  result.telemetryPath = (std::filesystem::path(result.outDir) / "telemetry.csv").string();
  render::writeFileAtomically(result.telemetryPath, csv);
  result.summary = summarize(rows, 1.0 / script.frameRate);
  result.summary.wallTime = wallTime;
  result.summaryPath = (std::filesystem::path(result.outDir) / "summary.json").string();
  std::vector<std::pair<std::string, std::string>> fields =
      runRecordFields(game, scriptPath, script, result);
  if (game.segment()) fields.emplace_back("segment", segmentName(*game.segment()));
  std::vector<std::pair<std::string, render::Json>> members;
  if (pixels) members.emplace_back("pixel_check", pixelCheckJson(comparePixelCheck(rows)));
  if (result.interruptedBy != 0) members.emplace_back("interrupted", interruptedJson(result, rows));
  render::writeFileAtomically(result.summaryPath,
                              render::jsonText(summaryJson(result.summary, fields, members)));
}

}  // namespace gamecam::game
