// A synthetic but realistic game frame for tests and benchmarks: sky gradient, a ground plane
// with a perspective grid, shaded boxes with hard edges, a brick texture and a capsule.
// Structured like a rendered frame (smooth areas, edges, texture), neither noise nor flat.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gamecam/render/scene_data.h>

namespace gamecam::render::testing {

/// Smooth value noise in [0, 1] (bilinear between hashed lattice values): texture-like detail.
inline double valueNoise(double x, double y) {
  auto hash = [](long ix, long iy) {
    std::uint32_t h = static_cast<std::uint32_t>(ix * 374761393L + iy * 668265263L);
    h = (h ^ (h >> 13)) * 1274126177u;
    return ((h ^ (h >> 16)) & 0xffff) / 65535.0;
  };
  const double fx = std::floor(x), fy = std::floor(y);
  const long ix = static_cast<long>(fx), iy = static_cast<long>(fy);
  const double tx = x - fx, ty = y - fy;
  const double a = hash(ix, iy), b = hash(ix + 1, iy), c = hash(ix, iy + 1),
               d = hash(ix + 1, iy + 1);
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

/// Two octaves of valueNoise(), like a grass or stone texture seen at a distance.
inline double textureNoise(double x, double y) {
  return 0.65 * valueNoise(x, y) + 0.35 * valueNoise(x * 4.1 + 17.0, y * 4.1 + 3.0);
}

/// Draws the frame at `time` seconds of a slow forward walk (time changes the grid phase and
/// moves the boxes sideways), so successive frames differ like a video's.
inline Image makeSyntheticFrame(int width, int height, double time = 0.0) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  const double horizon = height * 0.42;
  const double cx = width * 0.5;
  const double focal = width * 0.8;
  const double camHeight = 1.7;
  const double walk = time * 1.5;  // metres travelled

  auto put = [&](int x, int y, double r, double g, double b) {
    std::uint8_t* p = &image.rgba[(std::size_t(y) * width + x) * 4];
    p[0] = static_cast<std::uint8_t>(std::clamp(r, 0.0, 255.0));
    p[1] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
    p[2] = static_cast<std::uint8_t>(std::clamp(b, 0.0, 255.0));
    p[3] = 255;
  };

  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (y < horizon) {  // sky: blue at the top to pale at the horizon
        const double t = y / horizon;
        put(x, y, 70 + 130 * t, 120 + 100 * t, 200 + 40 * t);
        continue;
      }
      // ground: distance from the row, world x from the column
      const double dy = std::max(y - horizon, 0.5);
      const double z = camHeight * focal / dy;
      const double wx = (x - cx) * z / focal;
      const double wz = z + walk;
      const double fog = std::min(1.0, z / 60.0);
      const double lineWidth = 0.03 * z / 4.0 + 0.02;  // about a pixel wide at any distance
      const double fx = wx - std::floor(wx);
      const double fz = wz - std::floor(wz);
      const bool line = fx < lineWidth || fz < lineWidth;
      const double grass = textureNoise(wx * 6.0, wz * 6.0);  // texels ~1/6 m
      double r = 80 + 40 * grass, g = 105 + 45 * grass, b = 65 + 25 * grass;
      if (line) r = g = b = 45;
      put(x, y, r * (1 - fog) + 190 * fog, g * (1 - fog) + 210 * fog, b * (1 - fog) + 230 * fog);
    }
  }

  // Boxes: a lit front face with a vertical gradient, a darker side face, one with bricks.
  struct Box {
    double x0, x1, top, bottom, side;
    double r, g, b;
    bool bricks;
  };
  const double shift = std::fmod(time * 40.0, double(width) / 4);
  const Box boxes[] = {
      {0.10, 0.24, 0.30, 0.78, 0.05, 180, 90, 60, true},
      {0.55, 0.63, 0.22, 0.70, 0.03, 150, 150, 160, false},
      {0.75, 0.90, 0.38, 0.66, 0.04, 200, 170, 90, false},
  };
  for (const Box& box : boxes) {
    const int x0 = static_cast<int>(box.x0 * width + shift);
    const int x1 = static_cast<int>(box.x1 * width + shift);
    const int xs = static_cast<int>((box.x1 + box.side) * width + shift);
    const int y0 = static_cast<int>(box.top * height);
    const int y1 = static_cast<int>(box.bottom * height);
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y) {
      const double shade = 0.75 + 0.25 * (y - y0) / double(std::max(1, y1 - y0));
      for (int x = std::max(0, x0); x < std::min(width, xs); ++x) {
        double k = (x < x1 ? shade : shade * 0.55) * (0.88 + 0.12 * textureNoise(x * 0.4, y * 0.4));
        if (box.bricks && x < x1) {
          const int row = (y - y0) / 8;
          const int col = (x - x0 + (row % 2) * 8) / 16;
          const bool mortar = (y - y0) % 8 == 0 || (x - x0 + (row % 2) * 8) % 16 == 0;
          k *= mortar ? 0.5 : 0.9 + 0.1 * ((row * 7 + col * 3) % 4) / 3.0;
        }
        put(x, y, box.r * k, box.g * k, box.b * k);
      }
    }
  }

  // The player: a capsule with a darker facing marker.
  const double pcx = width * 0.42, pcy = height * 0.62, prx = width * 0.025, pry = height * 0.11;
  for (int y = static_cast<int>(pcy - pry); y <= static_cast<int>(pcy + pry); ++y) {
    for (int x = static_cast<int>(pcx - prx); x <= static_cast<int>(pcx + prx); ++x) {
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      const double u = (x - pcx) / prx, v = (y - pcy) / pry;
      if (u * u + v * v > 1.0) continue;
      const double light = 0.6 + 0.4 * std::max(0.0, -u * 0.6 - v * 0.5 + 0.6);
      const bool marker = v < -0.55 && std::abs(u) < 0.3;
      put(x, y, (marker ? 40 : 60) * light, (marker ? 40 : 110) * light,
          (marker ? 40 : 220) * light);
    }
  }
  return image;
}

}  // namespace gamecam::render::testing
