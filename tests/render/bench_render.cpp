// bench_render: frames per second of the full scene renderer next to a bare draw
// of the same triangles (one VBO, one minimal lit shader) and the clear +
// read-back floor, at 640x360, 1280x720 and 1920x1080, all in one process and
// run, each including glReadPixels of the whole frame.
//
//   bench_render [--backend=auto|egl|osmesa] [--no-malloc-tuning] [--prepass]
//                [--no-culling] [--back-to-front] [--without=grid,ground,fog,player,texture]
//                [benchmark flags]
// The switches show what each renderer feature costs.
//
// The scene is benchScene() below: change that one line to measure a real level.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <gamecam/render/backend.h>
#include <gamecam/render/llvmpipe_tuning.h>
#include <gamecam/render/renderer.h>

#include "shader_program.h"
#include "test_scenes.h"

namespace gamecam::render {
namespace {

/// The level to measure (about 100k triangles for now).
const SceneData& benchScene() {
  static const SceneData scene = testing::benchmarkScene(100000);
  return scene;
}

std::string g_backend = "auto";
RendererSettings g_settings;
/// Scene features switched off with --without=grid,ground,fog,player,texture,sky.
std::string g_without;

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

/// One backend per resolution with the renderer and the bare draw's buffers.
struct Rig {
  std::unique_ptr<Backend> backend;
  std::unique_ptr<Renderer> renderer;
  detail::ShaderProgram bare;
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei indexCount = 0;
  GLint viewProj = -1;
  Frame frame;         // scene only
  Frame overlayFrame;  // plus HUD, director's view and debug primitives
  Image image;

  Rig(int w, int h) : backend(createBackend(g_backend, w, h)) {
    renderer = std::make_unique<Renderer>(*backend, g_settings);
    SceneData scene = benchScene();
    if (g_without.find("texture") != std::string::npos) {
      for (Material& m : scene.materials) m.textureIndex = -1;
    }
    renderer->upload(scene);
    frame = testing::benchmarkFrame(scene, w, h);
    if (g_without.find("grid") != std::string::npos) frame.environment.grid.enabled = false;
    if (g_without.find("ground") != std::string::npos) frame.environment.ground.enabled = false;
    if (g_without.find("fog") != std::string::npos) frame.environment.fog.end = 0.0f;
    if (g_without.find("player") != std::string::npos) frame.player.visible = false;
    overlayFrame = frame;
    const Frame rich = testing::richFrame(w, h);
    overlayFrame.hud = rich.hud;
    overlayFrame.director = rich.director;
    const Eigen::Vector3f p = frame.player.feetPosition;
    overlayFrame.director.view.view = lookAt(p + Eigen::Vector3f(-9, 14, 14), p);

    backend->makeCurrent();
    bare = detail::ShaderProgram("bare", kBareVertex, nullptr, kBareFragment);
    viewProj = bare.uniform("uViewProj");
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
    indexCount = static_cast<GLsizei>(indices.size());
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STATIC_DRAW);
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
    renderer.reset();
  }

  /// Clear and read back: what every frame costs at least.
  void floorFrame() {
    backend->makeCurrent();
    glViewport(0, 0, backend->width(), backend->height());
    glEnable(GL_FRAMEBUFFER_SRGB);
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    backend->readPixels(image);
  }

  /// The same triangles in one draw call with a minimal lit shader, read back.
  void bareFrame() {
    backend->makeCurrent();
    glViewport(0, 0, backend->width(), backend->height());
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bare.use();
    const Eigen::Matrix4f vp = frame.main.projection * frame.main.view;
    glUniformMatrix4fv(viewProj, 1, GL_FALSE, vp.data());
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    backend->readPixels(image);
  }
};

const std::pair<int, int> kSizes[] = {{640, 360}, {1280, 720}, {1920, 1080}};

/// Destroyed in main(), before Mesa's exit handlers run.
std::map<std::pair<int, int>, std::unique_ptr<Rig>> g_rigs;

Rig& rig(int w, int h) {
  auto& r = g_rigs[{w, h}];
  if (!r) r = std::make_unique<Rig>(w, h);
  return *r;
}

/// Wall-clock fps and process CPU milliseconds per frame (all llvmpipe threads)
/// of the last (longest) run of each benchmark, for the summary table. On a
/// shared machine the CPU cost is the steadier figure.
struct Figures {
  double fps = 0.0;
  double cpuMs = 0.0;
};
std::map<std::string, std::map<int, Figures>> g_fps;

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <typename F>
void measure(benchmark::State& state, const char* kind, F frameFn) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Rig& r = rig(w, h);
  frameFn(r);  // warm up: shader variants, buffer residency
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  for (auto _ : state) {
    frameFn(r);
    benchmark::DoNotOptimize(r.image.rgba.data());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double frames = static_cast<double>(state.iterations());
  const double cpuMs = 1000.0 * (processCpuSeconds() - cpuStart) / frames;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = cpuMs;
  state.counters["triangles"] = static_cast<double>(benchScene().triangleCount());
  state.SetLabel(r.backend->name());
  // Best of the repetitions: the run least disturbed by other processes.
  Figures& best = g_fps[kind][h];
  best.fps = std::max(best.fps, frames / seconds);
  best.cpuMs = best.cpuMs > 0.0 ? std::min(best.cpuMs, cpuMs) : cpuMs;
}

void BM_Floor(benchmark::State& s) {
  measure(s, "floor", [](Rig& r) { r.floorFrame(); });
}
void BM_BareDraw(benchmark::State& s) {
  measure(s, "bare", [](Rig& r) { r.bareFrame(); });
}
void BM_Scene(benchmark::State& s) {
  measure(s, "scene", [](Rig& r) { r.renderer->render(r.frame, r.image); });
}
void BM_SceneWithOverlay(benchmark::State& s) {
  measure(s, "overlay", [](Rig& r) { r.renderer->render(r.overlayFrame, r.image); });
}

/// Registers every kind for one size after the other, so the four figures of a
/// table row are measured close together in time.
void registerBenchmarks() {
  for (const auto& [w, h] : kSizes) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    const std::pair<const char*, void (*)(benchmark::State&)> kinds[] = {
        {"floor", BM_Floor},
        {"bare_draw", BM_BareDraw},
        {"scene", BM_Scene},
        {"scene_overlay", BM_SceneWithOverlay}};
    for (const auto& [name, fn] : kinds) {
      benchmark::RegisterBenchmark((std::string(name) + "/" + size).c_str(), fn)
          ->Args({w, h})
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(1.0)
          ->Repetitions(3)
          ->ReportAggregatesOnly(false);
    }
  }
}

void printSummary() {
  std::printf("\n%zu triangles, backend %s%s%s%s%s; fps (process CPU ms per frame)\n",
              benchScene().triangleCount(), g_backend.c_str(),
              g_settings.depthPrepass ? ", depth pre-pass" : "",
              g_settings.frustumCulling ? "" : ", no culling",
              g_settings.frontToBack ? "" : ", chunks in upload order",
              g_without.empty() ? "" : (", without " + g_without).c_str());
  std::printf("%-10s %18s %18s %18s %18s %12s %12s\n", "size", "floor", "bare draw", "scene",
              "scene+overlay", "scene/bare", "+ovl/bare");
  for (const auto& [w, h] : kSizes) {
    auto get = [&](const char* k) {
      auto it = g_fps.find(k);
      if (it == g_fps.end()) return Figures{};
      auto jt = it->second.find(h);
      return jt == it->second.end() ? Figures{} : jt->second;
    };
    auto cell = [](const Figures& f) {
      char text[32];
      std::snprintf(text, sizeof text, "%7.1f (%6.1f)", f.fps, f.cpuMs);
      return std::string(text);
    };
    // Throughput ratios from the CPU cost (steady under load) and from wall time.
    auto ratio = [](const Figures& a, const Figures& b) {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f/%.2f", a.cpuMs > 0 ? b.cpuMs / a.cpuMs : 0.0,
                    b.fps > 0 ? a.fps / b.fps : 0.0);
      return std::string(text);
    };
    const Figures floor = get("floor"), bare = get("bare"), scene = get("scene"),
                  ovl = get("overlay");
    char size[32];
    std::snprintf(size, sizeof size, "%dx%d", w, h);
    std::printf("%-10s %18s %18s %18s %18s %12s %12s\n", size, cell(floor).c_str(),
                cell(bare).c_str(), cell(scene).c_str(), cell(ovl).c_str(),
                ratio(scene, bare).c_str(), ratio(ovl, bare).c_str());
  }
  std::printf(
      "best of the repetitions; ratios: throughput relative to the bare draw, from\n"
      "CPU cost / from wall-clock fps\n");
}

}  // namespace
}  // namespace gamecam::render

int main(int argc, char** argv) {
  bool tune = true;
  std::vector<char*> rest;
  // Repetitions of all rows interleaved at random, so a burst of load elsewhere
  // does not land on one row only (override with the flag itself).
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--backend=", 10) == 0) {
      gamecam::render::g_backend = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--prepass") == 0) {
      gamecam::render::g_settings.depthPrepass = true;
    } else if (std::strcmp(argv[i], "--back-to-front") == 0) {
      gamecam::render::g_settings.frontToBack = false;
    } else if (std::strcmp(argv[i], "--no-culling") == 0) {
      gamecam::render::g_settings.frustumCulling = false;
    } else if (std::strncmp(argv[i], "--without=", 10) == 0) {
      gamecam::render::g_without = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--no-malloc-tuning") == 0) {
      tune = false;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (tune) gamecam::render::tuneMallocForLlvmpipe();
  rest.insert(rest.begin() + 1, interleave);
  int n = static_cast<int>(rest.size());
  gamecam::render::registerBenchmarks();
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  gamecam::render::printSummary();
  gamecam::render::g_rigs.clear();
  benchmark::Shutdown();
  return 0;
}
