// What the overlay draws on top of the main view: HUD text lines and the
// picture-in-picture director's view with its debug primitives. Plain data.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/render/view.h>

namespace gamecam::render {

/// One line of HUD text (printable ASCII; other bytes show as '?').
struct HudLine {
  std::string text;
  Eigen::Vector4f color{1.0f, 1.0f, 1.0f, 1.0f};  ///< linear RGBA in [0, 1]
};

/// A corner of the framebuffer.
enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };

/// Text lines in a corner, on a dark translucent backdrop, drawn last over
/// everything (main view and director's view) with stb_easy_font.
struct Hud {
  std::vector<HudLine> lines;  ///< top to bottom; none: no HUD
  Corner corner = Corner::TopLeft;
  /// Pixels per font unit (a glyph is about 6 x 7 units, a line 12); 0: automatic,
  /// max(1, (framebuffer height + 120) / 240): 2 at 360 p, 3 at 720 p, 5 at 1080 p
  /// (about 1/20 of the height per line).
  int scale = 0;
  /// Gap between the backdrop and the framebuffer edges, pixels; -1: 3 x scale.
  int margin = -1;
  /// Gap between the backdrop's edge and the text, pixels; -1: 2 x scale.
  int padding = -1;
  /// Linear RGBA; HUD colours are blended in display (sRGB) space, so alpha 0.6
  /// darkens what is behind to 40 % of its on-screen brightness.
  Eigen::Vector4f backdropColor{0.0f, 0.0f, 0.0f, 0.6f};
};

/// Where a Hud lands in a framebuffer (see layoutHud()).
struct HudLayout {
  int scale = 1;                 ///< the resolved pixels per font unit
  PixelRect backdrop;            ///< the backdrop; empty when there are no lines
  std::vector<PixelRect> lines;  ///< each line's text box (width from stb_easy_font_width)
};

/// Resolves the automatic fields of `hud` and places it in a `width` x `height`
/// framebuffer exactly as the renderer will draw it.
HudLayout layoutHud(const Hud& hud, int width, int height);

/// A line or polyline in world space.
struct DebugPolyline {
  std::vector<Eigen::Vector3f> points;  ///< metres, world space; fewer than 2: nothing
  /// Per-point linear RGBA (e.g. a trail fading out); empty: `color` everywhere.
  std::vector<Eigen::Vector4f> colors;
  Eigen::Vector4f color{1.0f, 1.0f, 1.0f, 1.0f};  ///< linear RGBA
  bool closed = false;                            ///< also join the last point to the first
};

/// A sphere drawn as three wire great circles (XY, YZ, ZX planes).
struct DebugSphere {
  Eigen::Vector3f center{0.0f, 0.0f, 0.0f};       ///< metres
  float radius = 1.0f;                            ///< metres
  Eigen::Vector4f color{1.0f, 1.0f, 1.0f, 1.0f};  ///< linear RGBA
};

/// An axis-aligned box: a marker (a camera, a hit point) or a wire box.
struct DebugBox {
  Eigen::Vector3f center{0.0f, 0.0f, 0.0f};          ///< metres
  Eigen::Vector3f halfExtents{0.15f, 0.15f, 0.15f};  ///< metres
  Eigen::Vector4f color{1.0f, 1.0f, 1.0f, 1.0f};     ///< linear RGBA
  bool solid = true;                                 ///< lit faces; false: 12 edges
};

/// A camera glyph: lines from the eye to the four corners of its view rectangle
/// `length` metres ahead, that rectangle, and a small triangle on its top edge.
struct DebugFrustum {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();  ///< the camera's world -> eye
  float fovYDeg = 50.0f;                               ///< vertical field of view, degrees
  float aspect = 16.0f / 9.0f;                         ///< width / height
  float length = 1.0f;                                 ///< metres from the eye
  Eigen::Vector4f color{1.0f, 1.0f, 1.0f, 1.0f};       ///< linear RGBA
};

/// Debug geometry drawn only in the director's view, over its scene.
struct DebugPrimitives {
  std::vector<DebugPolyline> lines;
  std::vector<DebugSphere> spheres;
  std::vector<DebugBox> boxes;
  std::vector<DebugFrustum> frustums;
  float lineWidth = 2.0f;  ///< pixels
  /// Parts hidden behind level geometry are still drawn, with alpha scaled by
  /// this (0: hidden parts vanish, 1: drawn as if in front).
  float hiddenAlpha = 0.35f;
};

/// The picture-in-picture director's view: the same scene from a second camera
/// the game places (e.g. above and behind), in a bordered corner rectangle.
struct DirectorView {
  bool enabled = false;
  /// Its camera. view.viewport is the picture's rectangle inside the border; empty:
  /// automatic (see directorViewport()), so build the projection with that aspect.
  View view;
  int borderWidth = 2;                                   ///< pixels, drawn outside the viewport
  Eigen::Vector4f borderColor{1.0f, 0.75f, 0.1f, 1.0f};  ///< linear RGBA
  bool showPlayer = true;                                ///< draw the player glyph here
  /// Small label in the picture's top-left corner, in the border colour at about half
  /// the HUD's scale; empty: none.
  std::string title;
  DebugPrimitives debug;
  /// false: show the picture the renderer drew last for a director's view (the last frame with
  /// redraw true or without a kept picture of this size), whatever frame it came from, instead
  /// of drawing the level a second time; the border and the title are drawn anew. A game sets
  /// it to draw the picture at a lower rate than the main view (the demo: every 2nd frame).
  bool redraw = true;
};

/// The director's picture rectangle (inside the border) in a `width` x `height`
/// framebuffer: its view.viewport, or when that is empty one third of the
/// framebuffer's width and height in the bottom-right corner, margin
/// max(4, height / 60) pixels outside the border.
PixelRect directorViewport(const DirectorView& director, int width, int height);

}  // namespace gamecam::render
