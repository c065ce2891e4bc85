// Shared test scenes, frames and pixel helpers (see test_scenes.h).
#include "test_scenes.h"

#include <cmath>
#include <cstdlib>

#include <gamecam/render/view.h>

namespace gamecam::render::testing {
namespace {

Image checkerTexture(int size, int cells) {
  Image img;
  img.width = img.height = size;
  img.rgba.resize(static_cast<std::size_t>(size * size * 4));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const bool dark = ((x * cells / size) + (y * cells / size)) % 2 == 0;
      std::uint8_t* p = img.rgba.data() + 4 * (y * size + x);
      p[0] = dark ? 150 : 235;
      p[1] = dark ? 120 : 225;
      p[2] = dark ? 90 : 200;
      p[3] = 255;
    }
  }
  img.source = "checker";
  return img;
}

Material material(const std::string& name, float r, float g, float b, int texture = -1) {
  Material m;
  m.name = name;
  m.baseColor = Eigen::Vector4f(r, g, b, 1.0f);
  m.textureIndex = texture;
  return m;
}

/// Terrain height of benchmarkScene(), metres.
float heightAt(float x, float z) {
  return 0.8f * std::sin(0.11f * x) * std::cos(0.07f * z) + 0.3f * std::sin(0.37f * x + 0.23f * z) -
         0.5f;
}

}  // namespace

void addBox(SceneData& scene, const Eigen::Vector3f& center, const Eigen::Vector3f& halfExtents,
            int material, const std::string& name) {
  MeshData mesh;
  mesh.name = name;
  mesh.materialIndex = material;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero(), u = Eigen::Vector3f::Zero(),
                      v = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = static_cast<float>(sign);
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        mesh.positions.push_back(center + (n + c[0] * u + c[1] * v).cwiseProduct(halfExtents));
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back(0.5f * (c[0] + 1.0f), 0.5f * (c[1] + 1.0f));
      }
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  if (scene.meshes.empty()) scene.boundsMin = scene.boundsMax = mesh.positions.front();
  for (const auto& p : mesh.positions) {
    scene.boundsMin = scene.boundsMin.cwiseMin(p);
    scene.boundsMax = scene.boundsMax.cwiseMax(p);
  }
  scene.meshes.push_back(std::move(mesh));
}

SceneData boxScene() {
  SceneData scene;
  scene.materials.push_back(material("red", 0.6f, 0.1f, 0.1f));
  addBox(scene, {0.0f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.5f}, 0, "box");
  return scene;
}

Frame boxSceneFrame(int width, int height) {
  Frame f;
  f.main.view = lookAt({0.0f, 0.5f, 4.0f}, {0.0f, 0.5f, 0.0f});
  f.main.projection =
      perspective(50.0f, static_cast<float>(width) / static_cast<float>(height), 0.1f, 100.0f);
  Environment& env = f.environment;
  env.sky.zenithColor = env.sky.horizonColor = env.sky.nadirColor = kSkyColor;
  env.fog.start = env.fog.end = 0.0f;
  env.grid.enabled = false;
  env.light.sunDirection = {0.0f, 0.0f, -1.0f};
  env.light.sunColor = {1.0f, 1.0f, 1.0f};
  env.light.ambientColor = {0.25f, 0.25f, 0.25f};
  env.ground.color = {0.4f, 0.4f, 0.4f};
  env.ground.height = 0.0f;
  f.player.visible = false;
  return f;
}

SceneData richScene() {
  SceneData scene;
  scene.textures.push_back(checkerTexture(64, 8));
  scene.materials.push_back(material("floor", 1.0f, 1.0f, 1.0f, 0));
  scene.materials.push_back(material("wall", 0.55f, 0.5f, 0.45f));
  scene.materials.push_back(material("crate", 0.7f, 0.35f, 0.08f));
  addBox(scene, {0.0f, -0.1f, 0.0f}, {12.0f, 0.1f, 12.0f}, 0, "floor");
  addBox(scene, {0.0f, 1.5f, -8.0f}, {8.0f, 1.5f, 0.25f}, 1, "back wall");
  addBox(scene, {-8.0f, 1.5f, -2.0f}, {0.25f, 1.5f, 6.0f}, 1, "left wall");
  for (int i = 0; i < 5; ++i) {
    const float x = -4.0f + 2.0f * static_cast<float>(i);
    addBox(scene, {x, 0.4f + 0.1f * static_cast<float>(i), -4.0f},
           {0.4f, 0.4f + 0.1f * static_cast<float>(i), 0.4f}, 2, "crate " + std::to_string(i));
  }
  addBox(scene, {3.0f, 2.0f, 2.0f}, {0.3f, 2.0f, 0.3f}, 1, "pillar");
  return scene;
}

Frame richFrame(int width, int height) {
  Frame f;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Vector3f player(0.5f, 0.0f, 1.0f);
  const Eigen::Vector3f focus = player + Eigen::Vector3f(0.0f, 1.5f, 0.0f);
  const Eigen::Vector3f camera(-3.0f, 3.0f, 6.5f);
  f.main.view = lookAt(camera, focus);
  f.main.projection = perspective(50.0f, aspect, 0.1f, 500.0f);
  f.player.feetPosition = player;
  f.player.yawDeg = 15.0f;  // facing +X, a little towards the camera: the nose shows
  f.environment.fog.start = 10.0f;
  f.environment.fog.end = 120.0f;

  f.hud.lines = {{"t 12.50 s   frame 750", {1.0f, 1.0f, 1.0f, 1.0f}},
                 {"mode THIRD PERSON   avoidance ray+sphere", {1.0f, 1.0f, 1.0f, 1.0f}},
                 {"tpc angle 30.0 deg   distance 8.00 m", {1.0f, 1.0f, 1.0f, 1.0f}},
                 {"OCCLUDED", {1.0f, 0.1f, 0.05f, 1.0f}}};

  DirectorView& d = f.director;
  d.enabled = true;
  d.title = "DIRECTOR";
  const PixelRect r = directorViewport(d, width, height);
  d.view.view = lookAt(player + Eigen::Vector3f(-9.0f, 14.0f, 14.0f), player);
  d.view.projection =
      perspective(45.0f, static_cast<float>(r.width) / static_cast<float>(r.height), 0.5f, 200.0f);
  DebugPrimitives& dbg = d.debug;
  DebugPolyline ray;
  ray.points = {focus, camera};
  ray.color = {1.0f, 1.0f, 0.0f, 1.0f};
  dbg.lines.push_back(ray);
  DebugPolyline trail;
  for (int i = 0; i <= 20; ++i) {
    const float t = static_cast<float>(i) / 20.0f;
    trail.points.push_back(camera + Eigen::Vector3f(3.0f * t, 0.3f * std::sin(6.0f * t), 2.0f * t));
    trail.colors.emplace_back(0.2f, 1.0f, 1.0f, 1.0f - t);
  }
  dbg.lines.push_back(trail);
  dbg.spheres.push_back({camera, 0.6f, {0.3f, 1.0f, 0.3f, 1.0f}});
  dbg.boxes.push_back({camera, {0.2f, 0.2f, 0.2f}, {1.0f, 1.0f, 1.0f, 1.0f}, true});
  dbg.boxes.push_back({camera + Eigen::Vector3f(0.8f, 0.2f, 0.5f),
                       {0.15f, 0.15f, 0.15f},
                       {1.0f, 0.2f, 0.8f, 1.0f},
                       false});
  dbg.boxes.push_back({{0.5f, 1.2f, -3.6f}, {0.08f, 0.08f, 0.08f}, {1.0f, 0.1f, 0.1f, 1.0f}, true});
  DebugFrustum frustum;
  frustum.view = f.main.view;
  frustum.aspect = aspect;
  frustum.length = 1.5f;
  frustum.color = {1.0f, 1.0f, 1.0f, 1.0f};
  dbg.frustums.push_back(frustum);
  return f;
}

SceneData benchmarkScene(std::size_t targetTriangles) {
  SceneData scene;
  scene.textures.push_back(checkerTexture(256, 16));
  scene.materials.push_back(material("terrain", 0.45f, 0.5f, 0.3f));
  scene.materials.push_back(material("stone", 0.5f, 0.48f, 0.45f));
  scene.materials.push_back(material("tiles", 1.0f, 1.0f, 1.0f, 0));
  const float size = 150.0f;
  // About 45 % terrain, the rest boxes of 12 triangles.
  const int cells =
      std::max(2, static_cast<int>(std::sqrt(0.45 * static_cast<double>(targetTriangles) / 2.0)));
  MeshData terrain;
  terrain.name = "terrain";
  terrain.materialIndex = 0;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const float x = -0.5f * size + size * static_cast<float>(i) / static_cast<float>(cells);
      const float z = -0.5f * size + size * static_cast<float>(j) / static_cast<float>(cells);
      const float e = 0.05f;
      const Eigen::Vector3f n(heightAt(x - e, z) - heightAt(x + e, z), 2.0f * e,
                              heightAt(x, z - e) - heightAt(x, z + e));
      terrain.positions.emplace_back(x, heightAt(x, z), z);
      terrain.normals.push_back(n.normalized());
      terrain.uvs.emplace_back(x / 4.0f, z / 4.0f);
    }
  }
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (cells + 1) + i);
      const auto b = a + static_cast<std::uint32_t>(cells + 1);
      terrain.indices.insert(terrain.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  scene.meshes.push_back(std::move(terrain));
  const std::size_t boxes = (targetTriangles - scene.triangleCount()) / 12;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(boxes))));
  std::size_t made = 0;
  for (int j = 0; j < side && made < boxes; ++j) {
    for (int i = 0; i < side && made < boxes; ++i, ++made) {
      const float x =
          -0.5f * size + (static_cast<float>(i) + 0.5f) * size / static_cast<float>(side);
      const float z =
          -0.5f * size + (static_cast<float>(j) + 0.5f) * size / static_cast<float>(side);
      const float h = 0.3f + 1.5f * (0.5f + 0.5f * std::sin(1.7f * static_cast<float>(i) +
                                                            2.3f * static_cast<float>(j)));
      const float w = 0.25f + 0.2f * (0.5f + 0.5f * std::cos(0.9f * static_cast<float>(i * j)));
      addBox(scene, {x, heightAt(x, z) + h, z}, {w, h, w}, 1 + static_cast<int>(made % 2),
             "box " + std::to_string(made));
    }
  }
  return scene;
}

Frame benchmarkFrame(const SceneData& scene, int width, int height) {
  Frame f;
  const Eigen::Vector3f c = 0.5f * (scene.boundsMin + scene.boundsMax);
  const Eigen::Vector3f player(c.x(), heightAt(c.x(), c.z()), c.z());
  f.player.feetPosition = player;
  f.player.yawDeg = -90.0f;
  f.main.view = lookAt(player + Eigen::Vector3f(0.0f, 4.0f, 8.0f),
                       player + Eigen::Vector3f(0.0f, 1.5f, 0.0f));
  f.main.projection =
      perspective(50.0f, static_cast<float>(width) / static_cast<float>(height), 0.1f, 500.0f);
  f.environment.ground.height = scene.boundsMin.y();
  return f;
}

std::uint8_t srgbByte(float linear) {
  const float c = std::min(std::max(linear, 0.0f), 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(s * 255.0f));
}

std::array<std::uint8_t, 4> pixelAt(const Image& image, int x, int y) {
  const std::uint8_t* p = image.rgba.data() + 4 * (static_cast<std::size_t>(y) * image.width + x);
  return {p[0], p[1], p[2], p[3]};
}

bool pixelIs(const Image& image, int x, int y, const Eigen::Vector3f& linear, int tolerance) {
  const auto p = pixelAt(image, x, y);
  for (int c = 0; c < 3; ++c) {
    if (std::abs(static_cast<int>(p[c]) - static_cast<int>(srgbByte(linear[c]))) > tolerance) {
      return false;
    }
  }
  return true;
}

std::uint64_t imageHash(const Image& image) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint8_t b) {
    h ^= b;
    h *= 1099511628211ull;
  };
  for (int v : {image.width, image.height}) {
    for (int k = 0; k < 4; ++k) mix(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  for (std::uint8_t b : image.rgba) mix(b);
  return h;
}

std::string outputPath(const std::string& fileName) {
  const char* dir = std::getenv("GAMECAM_RENDER_TEST_OUT");
  return std::string(dir && *dir ? dir : GAMECAM_RENDER_TEST_OUT_DIR) + "/" + fileName;
}

}  // namespace gamecam::render::testing
