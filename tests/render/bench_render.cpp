// bench_render: frames per second of the tour as the demo game draws it (the real
// level, assets/levels/tour.obj, through the real renderer, along the real
// playthrough), next to a bare draw of the same triangles (the level, the ground
// disc and the player glyph in one VBO, one draw call, one minimal lit shader; the
// clear colour stands in for the sky), the same draw with a flat unlit shader (what the
// rasterizer itself costs) and the clear + read-back floor, at 640x360,
// 1280x720 and 1920x1080, all in one process and run, each including glReadPixels
// of the whole frame. With the video rows the same frames are also piped to ffmpeg
// (H.264, as `gamecam play --video` does), ffmpeg started before the clock:
// throughput against render-only, and against real time at the script's frame rate.
//
//   bench_render [--backend=auto|egl|osmesa] [--no-malloc-tuning] [--prepass]
//                [--no-culling] [--back-to-front]
//                [--without=grid,levelgrid,ground,fog,player,texture]
//                [--no-video] [--normal-encoder] [--segments=N] [--segment-length=N]
//                [--director-every=N] [--synthetic[=TRIANGLES]] [benchmark flags]
// The switches show what each renderer feature costs (levelgrid: the grid on the
// ground only); --normal-encoder runs ffmpeg as an ordinary process instead of under
// SCHED_IDLE (EncoderPriority). --director-every=N draws the overlay rows' director's picture
// on every N-th frame as the game does with FrameComposerOptions::directorEvery (default 2;
// 1: every frame). --synthetic measures a procedural level of about 100k triangles
// (one view) instead of the tour. GAMECAM_BENCH_DUMP=DIR writes each row's first frame as
// DIR/<row>-<height>.png, to look at what is measured.
//
// Under `valgrind --tool=callgrind` each row's timed frames are dumped as their own
// profile (CALLGRIND_DUMP_STATS_AT the row's name): instructions per frame, a
// figure the machine's load does not move, e.g.
//   valgrind --tool=callgrind bench_render --no-video --segments=2 --segment-length=6
//       --benchmark_filter='^(bare_draw|scene)/640x360' --benchmark_repetitions=1
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // no-ops unless run under callgrind
#else
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(name)
#endif
#include <glad/gl.h>

#include <gamecam/render/backend.h>
#include <gamecam/render/llvmpipe_tuning.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>
#include <gamecam/render/video_writer.h>

#include "generated_meshes.h"
#include "shader_program.h"
#include "test_scenes.h"
#include "tour_frames.h"

#ifndef GAMECAM_SOURCE_DIR
#define GAMECAM_SOURCE_DIR "."
#endif

namespace gamecam::render {
namespace {

std::string g_backend = "auto";
RendererSettings g_settings;
/// Scene features switched off with --without=grid,ground,fog,player,texture.
std::string g_without;
bool g_video = true;
EncoderPriority g_encoderPriority = EncoderPriority::Background;  // --normal-encoder: Normal
std::size_t g_synthetic = 0;  // triangles of the procedural level; 0: the tour
testing::TourSampling g_sampling;

const std::pair<int, int> kSizes[] = {{640, 360}, {1280, 720}, {1920, 1080}};

/// The level and the frames to draw at each size.
struct Workload {
  std::string name;
  SceneData level;
  double frameRate = 60.0;
  std::map<int, testing::TourFrames> bySize;  // by height
};
Workload g_work;

void loadWorkload() {
  if (g_synthetic > 0) {
    g_work.name = "procedural level, one view";
    g_work.level = testing::benchmarkScene(g_synthetic);
    for (const auto& [w, h] : kSizes) {
      testing::TourFrames f;
      f.width = w;
      f.height = h;
      f.scene.push_back(testing::benchmarkFrame(g_work.level, w, h));
      Frame o = f.scene.back();
      const Frame rich = testing::richFrame(w, h);
      o.hud = rich.hud;
      o.director = rich.director;
      const Eigen::Vector3f p = o.player.feetPosition;
      o.director.view.view = lookAt(p + Eigen::Vector3f(-9, 14, 14), p);
      f.overlay.push_back(o);
      g_work.bySize[h] = std::move(f);
    }
    return;
  }
  std::vector<std::pair<int, int>> sizes(std::begin(kSizes), std::end(kSizes));
  testing::RecordedTour tour = testing::recordTour(
      std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml", sizes, g_sampling);
  g_work.name = "the tour (" + std::to_string(tour.sizes[0].scene.size()) + " of its " +
                std::to_string(tour.playthroughFrames) +
                " frames: " + std::to_string(g_sampling.segments) + " stretches of " +
                std::to_string(g_sampling.segmentLength) + ")";
  g_work.level = std::move(tour.level);
  g_work.frameRate = tour.frameRate;
  for (testing::TourFrames& f : tour.sizes) g_work.bySize[f.height] = std::move(f);
}

constexpr const char* kBareVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
out vec3 vNormal;
void main() {
  vNormal = aNormal;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
)";

constexpr const char* kBareFragment = R"(#version 330 core
in vec3 vNormal;
out vec4 oColor;
void main() {
  float d = max(dot(normalize(vNormal), vec3(0.37, 0.86, 0.28)), 0.0);
  oColor = vec4(vec3(0.6) * (0.3 + 0.7 * d), 1.0);
}
)";

// The flat draw: the same triangles, one constant colour, nothing interpolated: what the
// rasterizer itself costs (setup, depth test, the colour write), the shading left out.
constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj * vec4(aPosition, 1.0); }
)";

constexpr const char* kFlatFragment = R"(#version 330 core
out vec4 oColor;
void main() { oColor = vec4(0.6, 0.6, 0.6, 1.0); }
)";

/// Whether --without= names `feature` (a comma-separated list).
bool without(const char* feature) {
  return ("," + g_without + ",").find("," + std::string(feature) + ",") != std::string::npos;
}

/// One backend per resolution with the renderer and the bare draw's buffers.
struct Rig {
  std::unique_ptr<Backend> backend;
  std::unique_ptr<Renderer> renderer;
  detail::ShaderProgram bare, flat;
  GLuint vao = 0, vbo = 0, ibo = 0;
  // Index ranges [first, count) of the level, the ground disc and the player glyph.
  std::pair<GLsizei, GLsizei> levelRange, groundRange, playerRange;
  GLint viewProj = -1, flatViewProj = -1;
  // The tail of the VBO the ground disc and the player glyph are written to each
  // frame, placed as the renderer places them (world space: one VBO, one draw).
  detail::TriangleMesh groundMesh, playerMesh;
  std::size_t dynamicFirstVertex = 0;
  std::vector<float> dynamicScratch;
  std::vector<Frame> frames;         // scene only
  std::vector<Frame> overlayFrames;  // plus HUD, director's view and debug primitives
  std::size_t next = 0;              // the frame to draw next
  Image image;

  Rig(int w, int h) : backend(createBackend(g_backend, w, h)) {
    renderer = std::make_unique<Renderer>(*backend, g_settings);
    SceneData scene = g_work.level;
    if (without("texture")) {
      for (Material& m : scene.materials) m.textureIndex = -1;
    }
    renderer->upload(scene);
    const testing::TourFrames& tf = g_work.bySize.at(h);
    frames = tf.scene;
    overlayFrames = tf.overlay;
    for (std::vector<Frame>* list : {&frames, &overlayFrames}) {
      for (Frame& frame : *list) {
        if (without("grid")) frame.environment.grid.enabled = false;
        if (without("levelgrid")) frame.environment.grid.onLevel = false;
        if (without("ground")) {
          frame.environment.ground.enabled = false;
        }
        if (without("fog")) frame.environment.fog.end = 0.0f;
        if (without("player")) frame.player.visible = false;
      }
    }

    backend->makeCurrent();
    bare = detail::ShaderProgram("bare", kBareVertex, nullptr, kBareFragment);
    viewProj = bare.uniform("uViewProj");
    flat = detail::ShaderProgram("flat", kFlatVertex, nullptr, kFlatFragment);
    flatViewProj = flat.uniform("uViewProj");
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    for (const MeshData& m : scene.meshes) {
      const auto base = static_cast<std::uint32_t>(vertices.size() / 6);
      for (std::size_t i = 0; i < m.positions.size(); ++i) {
        vertices.insert(vertices.end(), {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(),
                                         m.normals[i].x(), m.normals[i].y(), m.normals[i].z()});
      }
      for (std::uint32_t k : m.indices) indices.push_back(base + k);
    }
    // The ground disc and the player glyph (capsule + facing marker) of the frames.
    const PlayerGlyph& glyph = frames.front().player;
    const float playerHeight = std::max(glyph.height, 2.0f * glyph.radius);
    groundMesh = detail::groundDiscMesh();
    playerMesh = detail::capsuleMesh(glyph.radius, playerHeight);
    const detail::TriangleMesh marker = detail::facingMarkerMesh(glyph.radius, playerHeight);
    const auto capsuleVertices = static_cast<std::uint32_t>(playerMesh.vertices.size());
    playerMesh.vertices.insert(playerMesh.vertices.end(), marker.vertices.begin(),
                               marker.vertices.end());
    for (std::uint32_t k : marker.indices) playerMesh.indices.push_back(capsuleVertices + k);
    dynamicFirstVertex = vertices.size() / 6;
    auto range = [&](const std::vector<std::uint32_t>& from, std::uint32_t base) {
      const auto first = static_cast<GLsizei>(indices.size());
      for (std::uint32_t k : from) indices.push_back(base + k);
      return std::make_pair(first, static_cast<GLsizei>(from.size()));
    };
    levelRange = {0, static_cast<GLsizei>(indices.size())};
    const auto base = static_cast<std::uint32_t>(dynamicFirstVertex);
    groundRange = range(groundMesh.indices, base);
    playerRange =
        range(playerMesh.indices, base + static_cast<std::uint32_t>(groundMesh.vertices.size()));
    vertices.resize(vertices.size() +
                    6 * (groundMesh.vertices.size() + playerMesh.vertices.size()));
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<const void*>(12));
    glBindVertexArray(0);
  }

  ~Rig() {
    backend->makeCurrent();
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ibo);
    bare = detail::ShaderProgram();
    flat = detail::ShaderProgram();
    renderer.reset();
  }

  /// The frame after the last one drawn (frames and overlayFrames have the same views).
  std::size_t advance() {
    const std::size_t i = next;
    next = (next + 1) % frames.size();
    return i;
  }

  /// Clear and read back: what every frame costs at least.
  void floorFrame() {
    backend->makeCurrent();
    glViewport(0, 0, backend->width(), backend->height());
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    backend->readPixels(image);
  }

  /// Writes the ground disc and the player glyph of `frame`, placed as the renderer
  /// places them, in world space into the VBO's tail.
  void placeDynamicParts(const Frame& frame) {
    dynamicScratch.clear();
    auto put = [&](const detail::TriangleMesh& m, const Eigen::Matrix4f& model) {
      const Eigen::Matrix3f rs = model.topLeftCorner<3, 3>();
      const Eigen::Vector3f t = model.topRightCorner<3, 1>();
      for (const detail::SurfaceVertex& v : m.vertices) {
        const Eigen::Vector3f p =
            rs * Eigen::Vector3f(v.position[0], v.position[1], v.position[2]) + t;
        const Eigen::Vector3f n =
            (rs * Eigen::Vector3f(v.normal[0], v.normal[1], v.normal[2])).normalized();
        dynamicScratch.insert(dynamicScratch.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
      }
    };
    const Environment& env = frame.environment;
    const Eigen::Matrix4f toWorld = frame.main.view.inverse();
    const Eigen::Vector3f eye = toWorld.topRightCorner<3, 1>() / toWorld(3, 3);
    put(groundMesh, detail::groundDiscModel(eye, env.ground.height, env.ground.radius));
    put(playerMesh, detail::playerGlyphModel(frame.player.feetPosition, frame.player.yawDeg));
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(dynamicFirstVertex * 6 * sizeof(float)),
                    static_cast<GLsizeiptr>(dynamicScratch.size() * sizeof(float)),
                    dynamicScratch.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }

  /// The same triangles the tour frame draws (the level, the ground disc, the
  /// player glyph; not the sky dome, whose place the clear colour takes) in one
  /// draw call of one VBO with a minimal lit shader (`lit`) or one flat colour, from
  /// the same view, read back.
  void bareFrame(bool lit = true) {
    const Frame& frame = frames[advance()];
    backend->makeCurrent();
    glViewport(0, 0, backend->width(), backend->height());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    (lit ? bare : flat).use();
    const Eigen::Matrix4f vp = frame.main.projection * frame.main.view;
    glUniformMatrix4fv(lit ? viewProj : flatViewProj, 1, GL_FALSE, vp.data());
    placeDynamicParts(frame);
    // What the frame shows of the three ranges, in one draw call.
    GLsizei counts[3];
    const void* offsets[3];
    GLsizei ranges = 0;
    const bool ground = frame.environment.ground.enabled && frame.environment.ground.radius > 0.0f;
    const bool player = frame.player.visible && frame.player.inMainView;
    for (const auto& [r, shown] : {std::pair(levelRange, true), std::pair(groundRange, ground),
                                   std::pair(playerRange, player)}) {
      if (!shown) continue;
      counts[ranges] = r.second;
      offsets[ranges] =
          reinterpret_cast<const void*>(static_cast<std::size_t>(r.first) * sizeof(std::uint32_t));
      ++ranges;
    }
    glBindVertexArray(vao);
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, offsets, ranges);
    glBindVertexArray(0);
    backend->readPixels(image);
  }

  void sceneFrame() { renderer->render(frames[advance()], image); }
  void overlayFrame() { renderer->render(overlayFrames[advance()], image); }
};

/// Destroyed in main(), before Mesa's exit handlers run.
std::map<std::pair<int, int>, std::unique_ptr<Rig>> g_rigs;

Rig& rig(int w, int h) {
  auto& r = g_rigs[{w, h}];
  if (!r) r = std::make_unique<Rig>(w, h);
  return *r;
}

/// Wall-clock fps and CPU milliseconds per frame (all llvmpipe threads, plus
/// ffmpeg's for the video rows) of one run of a benchmark.
struct Figures {
  double fps = 0.0;
  double cpuMs = 0.0;
};
/// Every run of each kind and height, for the summary table.
std::map<std::string, std::map<int, std::vector<Figures>>> g_runs;

/// CPU seconds process `pid` has used so far (user + system, from /proc; 10 ms steps), 0
/// when it cannot be read.
double cpuSecondsOf(pid_t pid) {
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (!f) return 0.0;
  char text[1024] = {};
  const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  text[n] = 0;
  const char* p = std::strrchr(text, ')');  // the command name may hold spaces
  unsigned long utime = 0, stime = 0;
  if (!p || std::sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime,
                        &stime) != 2) {
    return 0.0;
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

double cpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

/// Runs frameFn once per iteration (the frames in order: every run of every row
/// draws the same frames); `video` also pipes each frame to ffmpeg and counts the
/// time until ffmpeg has written the file, and ffmpeg's CPU.
template <typename F>
void measure(benchmark::State& state, const char* kind, bool video, F frameFn) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Rig& r = rig(w, h);
  r.next = 0;
  frameFn(r);  // warm up: shader variants, buffer residency
  if (const char* dump = std::getenv("GAMECAM_BENCH_DUMP")) {
    // The first frame of each kind and size as a PNG, to look at what is measured.
    writePng(std::string(dump) + "/" + kind + "-" + std::to_string(h) + ".png", r.image);
  }
  r.next = 0;
  std::unique_ptr<VideoWriter> writer;
  std::string path;
  if (video) {
    path = "/tmp/gamecam-bench-render-" + std::to_string(getpid()) + ".mp4";
    VideoSettings vs;
    vs.width = w;
    vs.height = h;
    vs.framesPerSecond = g_work.frameRate;
    vs.priority = g_encoderPriority;
    writer = std::make_unique<VideoWriter>(path, vs);
    // ffmpeg takes ~0.2 s of CPU to start (loading ~215 libraries), 1.3 ms a frame over
    // the 144 measured frames but 0.04 ms over the tour's 4321: let it start before the
    // clock does, so the rows measure the steady state a playthrough runs in.
    writer->addFrame(r.image);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
  }
  const auto start = std::chrono::steady_clock::now();
  // ffmpeg's CPU counts from here, as the clock does: its start-up is left out of both.
  const double cpuStart = cpuSeconds(RUSAGE_SELF),
               childStart = cpuSeconds(RUSAGE_CHILDREN) +
                            (writer ? cpuSecondsOf(writer->encoderPid()) : 0.0);
  CALLGRIND_ZERO_STATS;
  for (auto _ : state) {
    frameFn(r);
    benchmark::DoNotOptimize(r.image.rgba.data());
    if (writer) writer->takeFrame(r.image);  // as `gamecam play --video` does
  }
  CALLGRIND_DUMP_STATS_AT(kind);
  if (writer) {
    writer->finish();
    std::remove(path.c_str());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double frames = static_cast<double>(state.iterations());
  const double childMs = 1000.0 * (cpuSeconds(RUSAGE_CHILDREN) - childStart) / frames;
  const double cpuMs = 1000.0 * (cpuSeconds(RUSAGE_SELF) - cpuStart) / frames + childMs;
  state.counters["fps"] = frames / seconds;
  if (video) state.counters["ffmpeg_cpu_ms"] = childMs;
  state.counters["cpu_ms"] = cpuMs;
  state.counters["triangles"] = static_cast<double>(g_work.level.triangleCount());
  state.SetLabel(r.backend->name());
  g_runs[kind][h].push_back({frames / seconds, cpuMs});
}

/// The median of each figure over the runs (interleaved at random with the other rows', so
/// every row's runs meet the same mix of the machine's states). Not the best run: the speed
/// of these shared machines drifts by up to 40 % within a minute, and the best runs of two
/// rows would compare two different moments.
Figures median(const std::vector<Figures>& runs) {
  if (runs.empty()) return {};
  auto middle = [&](auto field) {
    std::vector<double> v;
    for (const Figures& f : runs) v.push_back(f.*field);
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  return {middle(&Figures::fps), middle(&Figures::cpuMs)};
}

void BM_Floor(benchmark::State& s) {
  measure(s, "floor", false, [](Rig& r) { r.floorFrame(); });
}
void BM_BareDraw(benchmark::State& s) {
  measure(s, "bare", false, [](Rig& r) { r.bareFrame(); });
}
void BM_FlatDraw(benchmark::State& s) {
  measure(s, "flat", false, [](Rig& r) { r.bareFrame(false); });
}
void BM_Scene(benchmark::State& s) {
  measure(s, "scene", false, [](Rig& r) { r.sceneFrame(); });
}
void BM_SceneWithOverlay(benchmark::State& s) {
  measure(s, "overlay", false, [](Rig& r) { r.overlayFrame(); });
}
void BM_SceneVideo(benchmark::State& s) {
  measure(s, "scene+video", true, [](Rig& r) { r.sceneFrame(); });
}
void BM_SceneWithOverlayVideo(benchmark::State& s) {
  measure(s, "overlay+video", true, [](Rig& r) { r.overlayFrame(); });
}

/// Registers every kind for one size after the other.
void registerBenchmarks() {
  for (const auto& [w, h] : kSizes) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    std::vector<std::pair<const char*, void (*)(benchmark::State&)>> kinds = {
        {"floor", BM_Floor},
        {"flat_draw", BM_FlatDraw},
        {"bare_draw", BM_BareDraw},
        {"scene", BM_Scene},
        {"scene_overlay", BM_SceneWithOverlay}};
    if (g_video) {
      kinds.push_back({"scene_video", BM_SceneVideo});
      kinds.push_back({"scene_overlay_video", BM_SceneWithOverlayVideo});
    }
    const std::size_t frames = g_work.bySize.at(h).scene.size();
    for (const auto& [name, fn] : kinds) {
      auto* b = benchmark::RegisterBenchmark((std::string(name) + "/" + size).c_str(), fn);
      b->Args({w, h})->Unit(benchmark::kMillisecond)->UseRealTime();
      // The whole sample once per run, so every row draws the same frames.
      if (frames > 1) {
        b->Iterations(static_cast<benchmark::IterationCount>(frames));
      } else {
        b->MinTime(1.0);
      }
    }
  }
}

void printSummary() {
  std::printf("\n%s, %zu triangles, backend %s, director's picture every %d frame(s)%s%s%s%s\n",
              g_work.name.c_str(), g_work.level.triangleCount(), g_backend.c_str(),
              g_sampling.directorEvery, g_settings.depthPrepass ? ", depth pre-pass" : "",
              g_settings.frustumCulling ? "" : ", no culling",
              g_settings.frontToBack ? "" : ", chunks in upload order",
              g_without.empty() ? "" : (", without " + g_without).c_str());
  auto get = [](const char* k, int h) {
    auto it = g_runs.find(k);
    if (it == g_runs.end()) return Figures{};
    auto jt = it->second.find(h);
    return jt == it->second.end() ? Figures{} : median(jt->second);
  };
  auto cell = [](const Figures& f) {
    char text[32];
    std::snprintf(text, sizeof text, "%7.1f (%6.2f)", f.fps, f.cpuMs);
    return std::string(text);
  };
  // Throughput ratios from wall-clock fps and (in brackets) from the CPU cost.
  auto ratio = [](const Figures& a, const Figures& b) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f (%.2f)", b.fps > 0 ? a.fps / b.fps : 0.0,
                  a.cpuMs > 0 ? b.cpuMs / a.cpuMs : 0.0);
    return std::string(text);
  };
  std::printf("fps (CPU ms per frame, all threads); ratios: throughput from fps (from CPU)\n");
  std::printf("%-10s %17s %17s %17s %17s %17s %12s %12s %12s\n", "size", "floor", "flat draw",
              "bare draw", "scene", "scene+overlay", "scene/flat", "scene/bare", "+ovl/bare");
  for (const auto& [w, h] : kSizes) {
    const Figures floor = get("floor", h), flat = get("flat", h), bare = get("bare", h),
                  scene = get("scene", h), ovl = get("overlay", h);
    char size[32];
    std::snprintf(size, sizeof size, "%dx%d", w, h);
    std::printf("%-10s %17s %17s %17s %17s %17s %12s %12s %12s\n", size, cell(floor).c_str(),
                cell(flat).c_str(), cell(bare).c_str(), cell(scene).c_str(), cell(ovl).c_str(),
                ratio(scene, flat).c_str(), ratio(scene, bare).c_str(), ratio(ovl, bare).c_str());
  }
  if (g_video) {
    std::printf(
        "\nwith the video (H.264 through ffmpeg; CPU includes ffmpeg's); real time at %g Hz\n",
        g_work.frameRate);
    std::printf("%-10s %17s %12s %9s %17s %12s %9s\n", "size", "scene+video", "/scene", "x real",
                "overlay+video", "/overlay", "x real");
    for (const auto& [w, h] : kSizes) {
      const Figures scene = get("scene", h), ovl = get("overlay", h), sv = get("scene+video", h),
                    ov = get("overlay+video", h);
      char size[32];
      std::snprintf(size, sizeof size, "%dx%d", w, h);
      std::printf("%-10s %17s %12s %8.2fx %17s %12s %8.2fx\n", size, cell(sv).c_str(),
                  ratio(sv, scene).c_str(), sv.fps / g_work.frameRate, cell(ov).c_str(),
                  ratio(ov, ovl).c_str(), ov.fps / g_work.frameRate);
    }
  }
  std::size_t runs = 0;
  for (const auto& [kind, bySize] : g_runs) {
    for (const auto& [h, list] : bySize) runs = std::max(runs, list.size());
  }
  std::printf("medians of %zu runs per row, interleaved at random\n", runs);
}

}  // namespace
}  // namespace gamecam::render

int main(int argc, char** argv) {
  namespace r = gamecam::render;
  bool tune = true;
  std::vector<char*> rest;
  // Repetitions of all rows interleaved at random, so a burst of load elsewhere
  // does not land on one row only (override with the flag itself).
  // Five repetitions by default (the summary gives their medians).
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char repetitions[] = "--benchmark_repetitions=5";
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--backend=", 10) == 0) {
      r::g_backend = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--prepass") == 0) {
      r::g_settings.depthPrepass = true;
    } else if (std::strcmp(argv[i], "--back-to-front") == 0) {
      r::g_settings.frontToBack = false;
    } else if (std::strcmp(argv[i], "--no-culling") == 0) {
      r::g_settings.frustumCulling = false;
    } else if (std::strncmp(argv[i], "--without=", 10) == 0) {
      r::g_without = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--no-video") == 0) {
      r::g_video = false;
    } else if (std::strcmp(argv[i], "--normal-encoder") == 0) {
      r::g_encoderPriority = gamecam::render::EncoderPriority::Normal;
    } else if (std::strncmp(argv[i], "--segments=", 11) == 0) {
      r::g_sampling.segments = std::max(1, std::atoi(argv[i] + 11));
    } else if (std::strncmp(argv[i], "--segment-length=", 17) == 0) {
      r::g_sampling.segmentLength = std::max(1, std::atoi(argv[i] + 17));
    } else if (std::strncmp(argv[i], "--director-every=", 17) == 0) {
      r::g_sampling.directorEvery = std::max(1, std::atoi(argv[i] + 17));
    } else if (std::strcmp(argv[i], "--synthetic") == 0) {
      r::g_synthetic = 100000;
    } else if (std::strncmp(argv[i], "--synthetic=", 12) == 0) {
      r::g_synthetic = static_cast<std::size_t>(std::max(12, std::atoi(argv[i] + 12)));
    } else if (std::strcmp(argv[i], "--no-malloc-tuning") == 0) {
      tune = false;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (tune) r::tuneMallocForLlvmpipe();
  rest.insert(rest.begin() + 1, {interleave, repetitions});
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  try {
    r::loadWorkload();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 2;
  }
  r::registerBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  r::printSummary();
  r::g_rigs.clear();
  benchmark::Shutdown();
  return 0;
}
