// `gamecam play --compare`: the strategy list, the split-screen layout, and a real
// three-strategy comparison of the backwards-wall situation (EGL/llvmpipe, ffmpeg)
// whose per-strategy telemetry equals the single-strategy runs byte for byte.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>

#include "compare_play.h"
#include "demo_test_support.h"
#include "play_options.h"
#include "split_screen.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using namespace test;  // tempDir, slurp, run, runGamecam

std::string messageOf(const std::string& list) {
  try {
    parseStrategyList(list);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

// Situation e (backwards wall), shortened to 2.5 s at 30 Hz and 320x180: the player backs
// into the block from 1.0 s on, so by 2.0 s `none` is inside it and `ray` / `smart` are not.
fs::path writeShortWallScript(const fs::path& dir) {
  const fs::path p = dir / "short_wall.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/e_backwards_wall.obj\n"
                   << "frame_rate: 30\nduration: 2.5\nresolution: [320, 180]\n"
                   << "player: {position: [10, 0, 0], yaw: 0}\n"
                   << "camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, "
                      "avoidance: none}\n"
                   << "timeline:\n"
                   << "  - {at: 1.0, left_stick: [0, -1]}\n"
                   << "  - {at: 2.0, screenshot: backing_up}\n";
  return p;
}

// summary.json without the lines that differ between any two runs (wall time) or between
// a rendered and a --no-render run (the backend).
std::string comparableSummary(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.find("\"wall_time") != std::string::npos) continue;
    if (line.find("\"backend\"") != std::string::npos) continue;
    kept += line + "\n";
  }
  return kept;
}

// The pixels of `rect` of `image`, row by row.
std::vector<std::uint8_t> crop(const render::Image& image, const render::PixelRect& rect) {
  std::vector<std::uint8_t> out;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const auto* row = image.rgba.data() + (std::size_t(y) * image.width + rect.x) * 4;
    out.insert(out.end(), row, row + std::size_t(rect.width) * 4);
  }
  return out;
}

// Pixels of `a` and `b` (same size) whose colours differ by more than 24 in some channel.
int differingPixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < a.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(a[i + c]) - int(b[i + c])) > 24) {
        ++n;
        break;
      }
    }
  }
  return n;
}

TEST(CompareList, AcceptsTwoToFourDifferentStrategiesInTheirOrder) {
  EXPECT_EQ(parseStrategyList("none,ray,smart"),
            (std::vector<std::string>{"none", "ray", "smart"}));
  EXPECT_EQ(parseStrategyList("smart,none"), (std::vector<std::string>{"smart", "none"}));
  EXPECT_EQ(parseStrategyList("none,ray,sphere,ray+sphere").size(), 4u);
}

TEST(CompareList, RejectsUnknownRepeatedAndTooFewOrTooManyNamesSayingWhatToDo) {
  EXPECT_NE(messageOf("none,rya").find("unknown strategy 'rya'"), std::string::npos);
  EXPECT_NE(messageOf("none,rya").find("none|ray|sphere|ray+sphere|smart"), std::string::npos);
  EXPECT_NE(messageOf("ray,none,ray").find("'ray' is listed twice"), std::string::npos);
  EXPECT_NE(messageOf("ray").find("1 strategies; a split screen compares 2 to 4"),
            std::string::npos);
  EXPECT_NE(messageOf("none,ray,sphere,ray+sphere,smart").find("5 strategies"), std::string::npos);
  EXPECT_NE(messageOf("none,,ray").find("an empty name"), std::string::npos);
  EXPECT_NE(messageOf("").find("an empty name"), std::string::npos);
  EXPECT_NE(messageOf("ray,none,ray").find("--compare ray,none,ray: "), std::string::npos);
}

TEST(SplitScreenLayout, KeepsThePicturesAspectInEveryTileWithLabelsInside) {
  for (int n = kMinTiles; n <= kMaxTiles; ++n) {
    const std::vector<std::string> labels(std::size_t(n), "ray+sphere");
    const SplitScreenLayout l = splitScreenLayout(labels, 1280, 720);
    ASSERT_EQ(l.tiles.size(), std::size_t(n));
    ASSERT_EQ(l.labels.size(), std::size_t(n));
    const render::PixelRect whole{0, 0, 1280, 720};
    for (int i = 0; i < n; ++i) {
      const render::PixelRect& t = l.tiles[std::size_t(i)];
      EXPECT_EQ(t.width, 640);
      EXPECT_EQ(t.height, 360);
      EXPECT_TRUE(whole.contains(t.x, t.y) &&
                  whole.contains(t.x + t.width - 1, t.y + t.height - 1));
      const render::PixelRect& b = l.labels[std::size_t(i)];
      EXPECT_TRUE(whole.contains(b.x, b.y) &&
                  whole.contains(b.x + b.width - 1, b.y + b.height - 1));
      EXPECT_GE(b.height, 40) << "a big label";
      for (int j = 0; j < i; ++j) {  // tiles never overlap
        const render::PixelRect& u = l.tiles[std::size_t(j)];
        const bool apart = t.x >= u.x + u.width || u.x >= t.x + t.width || t.y >= u.y + u.height ||
                           u.y >= t.y + t.height;
        EXPECT_TRUE(apart) << n << " tiles: " << i << " and " << j;
      }
    }
  }
  // two tiles: side by side, centred, each label in the band above its tile
  const SplitScreenLayout two = splitScreenLayout({"none", "smart"}, 1280, 720);
  EXPECT_EQ(two.tiles[0].y, 180);
  EXPECT_EQ(two.tiles[1].x, 640);
  EXPECT_LT(two.labels[0].y + two.labels[0].height, two.tiles[0].y);
  // three: two on top, one centred below
  const SplitScreenLayout three = splitScreenLayout({"none", "ray", "smart"}, 1280, 720);
  EXPECT_EQ(three.tiles[2].x, 320);
  EXPECT_EQ(three.tiles[2].y, 360);
  EXPECT_THROW(splitScreenLayout({"none"}, 1280, 720), std::invalid_argument);
  EXPECT_THROW(splitScreenLayout({"none", "ray"}, 40, 40), std::invalid_argument);
}

render::Image solidImage(int width, int height, std::uint8_t grey) {
  render::Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(std::size_t(width) * height * 4, grey);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

const std::uint8_t* pixel(const render::Image& image, int x, int y) {
  return image.rgba.data() + (std::size_t(y) * image.width + x) * 4;
}

TEST(SplitScreen, CopiesEachTileIntoItsPlaceAndPaintsItsLabelAndCaption) {
  SplitScreen screen({"none", "smart"}, {{1, 0, 0}, {0, 1, 0}}, 640, 360);
  ASSERT_EQ(screen.tileWidth(), 320);
  ASSERT_EQ(screen.tileHeight(), 180);
  screen.place(0, solidImage(320, 180, 100));
  screen.place(1, solidImage(320, 180, 200));
  screen.setCaption({"a_ledge", "t 1.00 s"});
  const render::Image& image = screen.image();
  const SplitScreenLayout& l = screen.layout();
  const render::PixelRect& t0 = l.tiles[0];
  const render::PixelRect& t1 = l.tiles[1];
  EXPECT_EQ(pixel(image, t0.x + t0.width / 2, t0.y + t0.height / 2)[0], 100);
  EXPECT_EQ(pixel(image, t1.x + t1.width / 2, t1.y + t1.height / 2)[1], 200);
  EXPECT_EQ(pixel(image, 320, 5)[0], 0) << "black outside the tiles";
  // each label in its colour: pure red / pure green text on the dark backdrop
  auto count = [&](const render::PixelRect& r, int channel) {
    int n = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const std::uint8_t* p = pixel(image, x, y);
        n += p[channel] == 255 && p[(channel + 1) % 3] == 0 && p[(channel + 2) % 3] == 0;
      }
    }
    return n;
  };
  EXPECT_GT(count(l.labels[0], 0), 20);
  EXPECT_EQ(count(l.labels[0], 1), 0);
  EXPECT_GT(count(l.labels[1], 1), 20);
  // the caption: light text in the band below the tiles
  ASSERT_FALSE(l.caption.empty());
  int light = 0;
  for (int y = l.caption.y; y < l.caption.y + l.caption.height; ++y) {
    for (int x = l.caption.x; x < l.caption.x + l.caption.width; ++x)
      light += pixel(image, x, y)[0] > 150;
  }
  EXPECT_GT(light, 20);
  EXPECT_TRUE(splitScreenLayout({"a", "b", "c", "d"}, 640, 360).caption.empty());
  // a tile of the wrong size is refused, naming both sizes
  try {
    screen.place(0, solidImage(100, 100, 0));
    ADD_FAILURE() << "accepted a 100x100 tile";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("100x100, the tiles are 320x180"), std::string::npos)
        << e.what();
  }
}

TEST(GamecamCompare, BadStrategyListsAndConflictingOptionsExitWith2AndSayWhy) {
  const fs::path dir = tempDir("cli");
  const std::string script = writeShortWallScript(dir).string();
  std::string out;
  EXPECT_EQ(runGamecam("play " + script + " --compare none,teleport", &out), 2);
  EXPECT_NE(out.find("unknown strategy 'teleport'"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --compare ray,ray", &out), 2);
  EXPECT_NE(out.find("listed twice"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --compare smart", &out), 2);
  EXPECT_NE(out.find("2 to 4"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --compare none,ray,sphere,ray+sphere,smart", &out), 2);
  EXPECT_NE(out.find("2 to 4"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --compare none,ray --avoidance ray", &out), 2);
  EXPECT_NE(out.find("drop --avoidance"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --compare none,ray --no-render", &out), 2);
  EXPECT_NE(out.find("drop --no-render"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written for bad input";
  EXPECT_EQ(runGamecam("play --help", &out), 0);
  EXPECT_NE(out.find("--compare"), std::string::npos) << out;
}

// The real thing: three strategies on the backwards-wall situation through the CLI.
TEST(GamecamCompare, ThreeStrategiesMakeALabelledSplitScreenWithEachRunsOwnTelemetry) {
  const fs::path dir = tempDir("wall");
  const fs::path script = writeShortWallScript(dir);
  const fs::path out = dir / "out";
  const std::vector<std::string> strategies = {"none", "ray", "smart"};
  std::string log;
  ASSERT_EQ(runGamecam("play " + script.string() + " --compare none,ray,smart --quiet --out " +
                           out.string() + " --video " + (dir / "wall.mp4").string() + " --frames " +
                           (dir / "frames").string(),
                       &log),
            0)
      << log;

  // the video: one composed frame per simulated frame, the script's size, H.264
  std::string probe;
  ASSERT_EQ(run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
                    (dir / "wall.mp4").string(),
                &probe),
            0)
      << probe;
  EXPECT_EQ(probe, "h264,320,180,76\n");

  // per strategy: exactly what `--avoidance <s> --no-render` writes
  for (const std::string& s : strategies) {
    PlayOptions single;
    single.script = script.string();
    single.outDir = (dir / ("single_" + s)).string();
    single.render = false;
    single.avoidance = s;
    single.quiet = true;
    play(single);
    const std::string csv = slurp(out / s / "telemetry.csv");
    EXPECT_FALSE(csv.empty()) << s;
    EXPECT_EQ(csv, slurp(fs::path(single.outDir) / "telemetry.csv")) << s;
    EXPECT_EQ(comparableSummary(out / s / "summary.json"),
              comparableSummary(fs::path(single.outDir) / "summary.json"))
        << s;
  }

  // the screenshot at 2.0 s is the composed frame 60 of the sequence
  const std::string shot = slurp(out / "backing_up.png");
  ASSERT_FALSE(shot.empty());
  EXPECT_EQ(shot, slurp(dir / "frames" / "frame_00060.png"));

  // at 2.0 s `none` stands in the wall, `ray` and `smart` in front of it (a few cm apart):
  // the tiles of cameras that stand apart show different pictures (labels left out)
  const render::Image frame = render::readPng((dir / "frames" / "frame_00060.png").string());
  const SplitScreenLayout layout = splitScreenLayout(strategies, 320, 180);
  std::vector<std::vector<std::uint8_t>> tiles;
  std::vector<Eigen::Vector3f> cameras;
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    render::Image unlabelled = frame;
    render::PixelRect box = layout.labels[i];
    paintRect(unlabelled, box, Eigen::Matrix<std::uint8_t, 3, 1>(0, 0, 0), 1.0f);
    tiles.push_back(crop(unlabelled, layout.tiles[i]));
    std::istringstream csv(slurp(out / strategies[i] / "telemetry.csv"));
    std::string row;
    for (int line = 0; line <= 61; ++line) std::getline(csv, row);  // header, frames 0..60
    std::vector<std::string> cells;
    std::stringstream cellStream(row);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells[0], "60");
    cameras.emplace_back(std::stof(cells[7]), std::stof(cells[8]), std::stof(cells[9]));
  }
  ASSERT_GT((cameras[0] - cameras[1]).norm(), 0.5f) << "none and ray apart, as the test needs";
  const int tilePixels = layout.tiles[0].width * layout.tiles[0].height;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < i; ++j) {
      if ((cameras[std::size_t(i)] - cameras[std::size_t(j)]).norm() < 0.5f) continue;
      EXPECT_GT(differingPixels(tiles[std::size_t(i)], tiles[std::size_t(j)]), tilePixels / 20)
          << strategies[std::size_t(i)] << " vs " << strategies[std::size_t(j)];
    }
  }
  // every label is painted in its strategy's colour
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    const render::PixelRect& box = layout.labels[i];
    const Eigen::Vector3f c = strategyColor(strategies[i]);
    int inColour = 0;
    const std::vector<std::uint8_t> label = crop(frame, box);
    for (std::size_t p = 0; p + 3 < label.size(); p += 4) {
      // sRGB of the label colour: a channel at 1.0 is 255, one below 0.2 stays under ~125
      bool match = true;
      for (int k = 0; k < 3; ++k) {
        if (c[k] >= 0.99f && label[p + k] < 230) match = false;
        if (c[k] <= 0.2f && label[p + k] > 140) match = false;
      }
      inColour += match;
    }
    EXPECT_GT(inColour, 8) << strategies[i] << "'s label";
  }
}

}  // namespace
}  // namespace gamecam::game
