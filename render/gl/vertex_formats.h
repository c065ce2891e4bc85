// CPU-side vertex layouts shared by the mesh builders and the renderer (private).
#pragma once

#include <cstdint>
#include <vector>

namespace gamecam::render::detail {

/// A lit-surface vertex: attributes 0 (position), 1 (normal), 2 (uv). 32 bytes.
struct SurfaceVertex {
  float position[3];  ///< metres
  float normal[3];    ///< unit
  float uv[2];
};

/// A lit-surface vertex with its own colour (attribute 3), for debug boxes.
struct ColoredSurfaceVertex {
  float position[3];
  float normal[3];
  float uv[2];
  float color[4];  ///< linear RGBA
};

/// A debug line end point: attributes 0 (position) and 3 (colour).
struct LineVertex {
  float position[3];  ///< metres, world space
  float color[4];     ///< linear RGBA
};

/// A screen-space vertex: attributes 0 (pixel position, y down) and 3 (colour).
struct ScreenVertex {
  float pixel[2];  ///< pixels from the top-left corner
  float color[4];  ///< linear RGBA
};

/// Indexed triangles of SurfaceVertex.
struct TriangleMesh {
  std::vector<SurfaceVertex> vertices;
  std::vector<std::uint32_t> indices;  ///< 3 per triangle
};

}  // namespace gamecam::render::detail
