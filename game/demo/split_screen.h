// SplitScreen: the layout of 2 to 4 equally sized tiles in one picture and the
// CPU composition of the tiles' pictures, each with a big label, into it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/render/scene_data.h>
#include <gamecam/render/view.h>

namespace gamecam::game {

/// Where the tiles and their labels land in a `width` x `height` picture.
///
/// Every tile is width / 2 x height / 2 pixels, so it keeps the picture's aspect
/// ratio (the game cameras' projection is built for it) and stays readable:
/// 2 tiles side by side, vertically centred, labels in the bands above them;
/// 3 tiles as two on top and one centred below; 4 tiles 2 x 2. With 3 and 4 tiles
/// the labels sit in each tile's top-right corner (the HUD is top-left, the
/// director's view bottom-right).
struct SplitScreenLayout {
  int width = 0;                          ///< pixels, the whole picture
  int height = 0;                         ///< pixels
  std::vector<render::PixelRect> tiles;   ///< one per tile, in order
  std::vector<render::PixelRect> labels;  ///< the label box of each tile (backdrop included)
  int labelScale = 1;                     ///< pixels per stb_easy_font unit of the labels
  /// The free area for a caption (script, time): the band below 2 tiles, the left of the
  /// bottom row with 3; empty with 4.
  render::PixelRect caption;
};

/// The smallest number of tiles a split screen has.
constexpr int kMinTiles = 2;
/// The largest number of tiles a split screen has.
constexpr int kMaxTiles = 4;

/// Lays out `labels.size()` tiles (kMinTiles..kMaxTiles) in a `width` x `height`
/// picture (each at least 32 x 32). Throws std::invalid_argument otherwise.
SplitScreenLayout splitScreenLayout(const std::vector<std::string>& labels, int width, int height);

/// Composes tile pictures into one picture with a fixed layout and labels.
class SplitScreen {
 public:
  /// `labels` name the tiles (printable ASCII); `colors` (linear RGB in [0, 1], one per
  /// label) colour their text. Throws std::invalid_argument like splitScreenLayout().
  SplitScreen(const std::vector<std::string>& labels, const std::vector<Eigen::Vector3f>& colors,
              int width, int height);

  const SplitScreenLayout& layout() const { return layout_; }
  /// Pixels of one tile: what each tile's picture must measure.
  int tileWidth() const { return layout_.tiles.front().width; }
  int tileHeight() const { return layout_.tiles.front().height; }

  /// Copies `tile` (tileWidth() x tileHeight(), RGBA8 sRGB, top row first) into tile
  /// `index` and draws its label over it. Throws std::invalid_argument on a bad size.
  void place(int index, const render::Image& tile);
  /// Writes `lines` (printable ASCII, top to bottom) into the layout's caption area, over
  /// what an earlier call wrote there; nothing when the layout has no caption area.
  void setCaption(const std::vector<std::string>& lines);
  /// The picture: black outside the tiles, a dark line between touching tiles.
  const render::Image& image() const { return image_; }

 private:
  SplitScreenLayout layout_;
  std::vector<std::string> labels_;
  std::vector<Eigen::Vector3f> colors_;
  render::Image image_;
};

/// Paints `text` (printable ASCII) with stb_easy_font into `image`: its top-left corner at
/// pixel (x, y), `scale` pixels per font unit, opaque `color` (sRGB-encoded RGB bytes).
/// Clipped to the image.
void paintText(render::Image& image, const std::string& text, int x, int y, int scale,
               const Eigen::Matrix<std::uint8_t, 3, 1>& color);

/// Blends `color` (sRGB-encoded RGB bytes) with `alpha` in [0, 1] over `rect` of `image`,
/// in display space (as the renderer's HUD backdrop). Clipped to the image.
void paintRect(render::Image& image, const render::PixelRect& rect,
               const Eigen::Matrix<std::uint8_t, 3, 1>& color, float alpha);

/// The width of `text` in stb_easy_font units.
int textWidthUnits(const std::string& text);

}  // namespace gamecam::game
