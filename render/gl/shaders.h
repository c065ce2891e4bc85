// GLSL 3.30 core sources of every program the renderer uses (private).
#pragma once

namespace gamecam::render::detail::shaders {

/// Lit surfaces: level meshes, the ground, the player, solid debug boxes. Without
/// a #version line: prepend "#version 330 core" and the variant's #defines
/// (TEXTURE, GRID, VERTEX_COLOR, MODEL, DEPTH_ONLY, PIXEL_ENCODE). Attributes: 0 position,
/// 1 normal, 2 uv, 3 colour. Every program writes sRGB-encoded colours (the framebuffer is
/// plain RGBA8); their inputs (uniforms, attributes) are linear, except the screen program's.
extern const char* const kSurfaceVertex;
extern const char* const kSurfaceFragment;

/// The sky gradient on a dome around the eye, at the far plane. Attribute 0: the
/// vertex's unit direction.
extern const char* const kSkyVertex;
extern const char* const kSkyFragment;

/// Debug lines widened to screen-space quads by a geometry shader.
/// Attributes: 0 position, 3 colour.
extern const char* const kLineVertex;
extern const char* const kLineGeometry;
extern const char* const kLineFragment;

/// Screen-space coloured triangles in pixels (HUD backdrop and text).
/// Attributes: 0 pixel position, 3 colour (sRGB-encoded already, blended as it is).
extern const char* const kScreenVertex;
extern const char* const kScreenFragment;

}  // namespace gamecam::render::detail::shaders
