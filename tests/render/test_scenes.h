// Scenes and frames shared by the render tests, the probe child process and
// bench_render: a known box scene, a rich frame using every feature, and a
// ~100k-triangle benchmark level; plus pixel helpers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <gamecam/render/frame.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::render::testing {

/// Appends an axis-aligned box (24 vertices, 12 triangles, outward normals, uv 0..1
/// per face) of material `material` to `scene` and grows its bounds.
void addBox(SceneData& scene, const Eigen::Vector3f& center, const Eigen::Vector3f& halfExtents,
            int material, const std::string& name);

/// The known scene: one 1 m box, material 0 (linear 0.6, 0.1, 0.1), standing on
/// the ground at the origin (y 0..1).
SceneData boxScene();

/// Looks at boxScene() horizontally from 3.5 m in front of the box's front (+Z)
/// face, 50 degree vertical field of view. A plain environment with known colours:
/// a uniform sky (kSkyColor), grid and fog off, ambient 0.25, a white sun shining
/// straight along -Z, grey ground, no player, no overlay.
Frame boxSceneFrame(int width, int height);

/// Expected linear colours of boxSceneFrame(): the box's lit front face, the
/// ground (ambient only) and the sky.
inline const Eigen::Vector3f kBoxFaceColor{0.75f, 0.125f, 0.125f};
inline const Eigen::Vector3f kGroundColor{0.1f, 0.1f, 0.1f};
inline const Eigen::Vector3f kSkyColor{0.2f, 0.4f, 0.8f};

/// A small level with a textured floor slab, coloured boxes and pillars.
SceneData richScene();

/// richScene() from a third-person camera, with everything on: grid, fog, sky
/// gradient, the player, a HUD and the director's view with debug primitives.
Frame richFrame(int width, int height);

/// A procedural level of about `targetTriangles` triangles: rolling terrain and
/// rows of boxes in three materials (one textured), about 150 m across.
SceneData benchmarkScene(std::size_t targetTriangles = 100000);

/// A third-person view over `scene` (its bounds centre), no overlay.
Frame benchmarkFrame(const SceneData& scene, int width, int height);

/// The 8-bit sRGB encoding of a linear value in [0, 1].
std::uint8_t srgbByte(float linear);

/// RGBA at pixel (x, y), y from the top.
std::array<std::uint8_t, 4> pixelAt(const Image& image, int x, int y);

/// True when pixel (x, y) is within `tolerance` of the sRGB encoding of `linear`
/// in every colour channel.
bool pixelIs(const Image& image, int x, int y, const Eigen::Vector3f& linear, int tolerance = 1);

/// 64-bit FNV-1a of the pixels (and size).
std::uint64_t imageHash(const Image& image);

/// Where tests write PNGs to look at: $GAMECAM_RENDER_TEST_OUT, or the build dir.
std::string outputPath(const std::string& fileName);

}  // namespace gamecam::render::testing
