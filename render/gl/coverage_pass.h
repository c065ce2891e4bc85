// CoveragePass: counts the player's visible and total pixels of a view with occlusion queries
// (the level's depth, then the capsule against it; the capsule alone in picture-sized tiles
// around the picture), for checking the game's sampled shot judgement (private).
#pragma once

#include <Eigen/Core>
#include <glad/gl.h>

#include <gamecam/render/frame.h>
#include <gamecam/render/player_coverage.h>
#include <gamecam/render/scene_data.h>

#include "gpu_scene.h"
#include "shader_program.h"
#include "stream_buffer.h"

namespace gamecam::render::detail {

/// Tiles counted on each side of the picture, at most: a capsule reaching further (only
/// possible within millimetres of the near plane) is counted up to there.
constexpr int kMaxCoverageTiles = 64;

/// The range of picture-sized tiles (tile (0, 0) is the picture, tile (i, j) its copy i
/// widths right and j heights up) that the axis-aligned box lo..hi (m, world) covers in front
/// of the near plane of `viewProj` (an OpenGL projection times view). Empty (first > last)
/// when nothing of the box lies in front of the near plane.
struct TileRange {
  int firstX = 0, lastX = -1, firstY = 0, lastY = -1;
  bool empty() const { return firstX > lastX || firstY > lastY; }
};
TileRange coverageTiles(const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& lo,
                        const Eigen::Vector3f& hi);

/// The pass's GL objects: a position-only program and the capsule's mesh. Needs its context
/// current; draws into the bound framebuffer.
class CoveragePass {
 public:
  CoveragePass();
  CoveragePass(const CoveragePass&) = delete;
  CoveragePass& operator=(const CoveragePass&) = delete;
  ~CoveragePass();

  /// Counts `player` in `view` (drawn into `rect` of a framebuffer `fbHeight` pixels high)
  /// against `scene`. Clobbers depth; leaves the colour buffer alone unless `paint`: then
  /// `rect` shows the count's picture (the level dark grey, the visible capsule white, black
  /// elsewhere).
  PlayerCoverage count(const GpuScene& scene, const View& view, const PixelRect& rect,
                       const PlayerGlyph& player, int fbHeight, bool paint);
  /// Forgets the GL objects without deleting them (their context is gone).
  void abandon();

 private:
  void useCapsule(float radius, float height);
  void drawCapsule(const Eigen::Matrix4f& mvp);

  ShaderProgram program_;
  GLint mvp_ = -1, color_ = -1;
  StreamBuffer capsule_;
  GLsizei capsuleIndices_ = 0;
  float radius_ = -1.0f, height_ = -1.0f;
  GLuint query_ = 0;
};

}  // namespace gamecam::render::detail
