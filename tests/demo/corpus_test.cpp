// The corpus of real levels (ctest -L corpus): TORCS's alpine-1 and street-1 tracks (Debian
// torcs-data), the FZK house (IFC) and the textured glTF 2.0 and FBX samples of Debian's
// assimp-testmodels load as packaged, textures and all; on each (the samples, single models,
// with the script's level_ground under them) a minute of seeded random play from the corpus
// script's spawn meets the camera's goals. Their golden shots are tests/golden/corpus/ and
// house/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/game/level_loader.h>
#include <gamecam/game/script.h>
#include <gamecam/render/atomic_file.h>

#include "demo_test_support.h"
#include "ground_height.h"
#include "level_assets.h"
#include "play_options.h"
#include "random_play.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

std::string Script(const std::string& name) {
  return std::string(GAMECAM_SOURCE_DIR) + "/scripts/" + name + ".yaml";
}

struct Corpus {
  std::string file;  // the level
  bool zUp;          // its up axis
  int minTextures;   // textures decoded at least
  float minAcross;   // m, horizontal bounding-box diagonal at least
};

void PrintTo(const Corpus& c, std::ostream* os) { *os << c.file; }

class CorpusLoads : public testing::TestWithParam<Corpus> {};

TEST_P(CorpusLoads, AsPackagedWithItsTexturesDecodedAndTheMissingOnesWarned) {
  const Corpus& c = GetParam();
  ASSERT_TRUE(fs::exists(c.file)) << c.file << " is missing: scripts/install-deps test installs it";
  LevelLoadOptions options;
  if (c.zUp) options.upAxis = UpAxis::Z;
  std::vector<std::string> warnings;
  options.warn = [&warnings](const std::string& m) { warnings.push_back(m); };
  const render::SceneData scene = LoadLevel(c.file, options);
  const Eigen::Vector3f size = scene.boundsMax - scene.boundsMin;
  std::printf("%s: %zu triangles, %.0f x %.0f x %.0f m, %zu textures decoded, %zu warned\n",
              c.file.c_str(), scene.triangleCount(), size.x(), size.y(), size.z(),
              scene.textures.size(), warnings.size());
  for (const std::string& w : warnings) std::printf("  %s\n", w.c_str());
  EXPECT_GE(static_cast<int>(scene.textures.size()), c.minTextures);
  EXPECT_GE(std::hypot(size.x(), size.z()), c.minAcross);
  for (const auto& t : scene.textures) {
    EXPECT_EQ(t.rgba.size(), std::size_t(t.width) * t.height * 4) << t.source;
  }
  // strict: the same level is refused when a texture warned, with the warning's text
  options.textures = TextureLoading::Strict;
  if (warnings.empty()) {
    EXPECT_NO_THROW(LoadLevel(c.file, options));
  } else {
    EXPECT_THROW(LoadLevel(c.file, options), LevelError);
  }
}

const char* kTorcs = "/usr/share/games/torcs/tracks/road/";
const char* kModels = "/usr/share/assimp/models/";

INSTANTIATE_TEST_SUITE_P(
    Corpus, CorpusLoads,
    testing::Values(
        Corpus{std::string(kTorcs) + "alpine-1/alpine-1.acc", false, 15, 1800.0f},
        Corpus{std::string(kTorcs) + "street-1/street-1.acc", false, 15, 2700.0f},
        Corpus{std::string(kModels) + "IFC/AC14-FZK-Haus.ifc", true, 0, 20.0f},
        Corpus{std::string(kModels) + "glTF2/BoxTextured-glTF/BoxTextured.gltf", false, 1, 1.0f},
        Corpus{std::string(kModels) + "FBX/embedded_ascii/box_embedded_texture_fragmented.fbx",
               false, 1, 1.0f}));

TEST(CorpusCli, AlpineOneWarnsLenientlyFailsStrictlyAndReadsNoTextureWithoutRendering) {
  const std::string script = Script("corpus/alpine-1");
  const fs::path dir = test::tempDir("corpus_cli");
  std::string out;
  EXPECT_EQ(
      test::runGamecam("play " + script + " --size 320x180 --out " + (dir / "a").string(), &out), 0)
      << out;
  EXPECT_NE(out.find("warning: /usr/share/games/torcs/tracks/road/alpine-1/alpine-1.acc: "
                     "material #"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("pylon1.rgb' not found"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "a" / "alpine_road.png"));
  EXPECT_EQ(
      test::runGamecam("play " + script + " --strict-assets --out " + (dir / "b").string(), &out),
      2)
      << out;
  EXPECT_NE(out.find("not found"), std::string::npos) << out;
  EXPECT_NE(out.find("strict_assets"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "b" / "summary.json")) << "nothing written";
  EXPECT_EQ(
      test::runGamecam(
          "play " + script + " --strict-assets --no-render --out " + (dir / "c").string(), &out),
      0)
      << "no texture is read without rendering: " << out;
  EXPECT_EQ(out.find("warning:"), std::string::npos) << out;
  fs::remove_all(dir);
}

struct Walkable {
  std::string script;  // below scripts/, without .yaml
  double maxBadShots;  // the bound on the bad-shot fraction (the camera issue's: 0.02)
  // The play seed. The two samples are the same 10 m cube (5 m apart in height), so one seed
  // would play the same minute on both: the FBX gets another.
  std::uint64_t seed = 16;
};

void PrintTo(const Walkable& w, std::ostream* os) { *os << w.script; }

class CorpusRandomPlay : public testing::TestWithParam<Walkable> {};

TEST_P(CorpusRandomPlay, AMinuteFromTheSpawnMeetsTheCamerasGoals) {
  const std::string scriptPath = Script(GetParam().script);
  const game::Script script = LoadScript(scriptPath);
  RandomPlayOptions p;
  p.seed = GetParam().seed;
  p.duration = 60.0;
  p.level = fs::absolute(script.level).lexically_normal().string();
  p.levelUpAxis = script.levelUpAxis;
  p.levelScale = script.levelScale;
  p.levelGround = script.levelGround;
  p.spawnFeet = script.player.position.cast<double>();
  p.spawnYawDeg = script.player.yawDeg;
  p.comment = "corpus: " + scriptPath + ", seed " + std::to_string(p.seed);
  const fs::path dir = test::tempDir("corpus_" + fs::path(scriptPath).stem().string());
  PlayOptions play;
  play.script = (dir / "random.yaml").string();
  play.outDir = (dir / "run").string();
  play.render = false;
  play.quiet = true;
  render::writeFileAtomically(play.script, RandomPlayScript(p));
  const Summary s = game::play(play).summary;
  const double bad = s.judgedFrames > 0 ? double(s.badShotFrames) / s.judgedFrames : 0.0;
  std::printf(
      "%s: %d frames, %d cuts, %d penetrating (deepest %.3f m), %.2f %% bad shots of %d judged "
      "(unseen %d, inside %d, close %d; longest %.2f s), %d non-finite\n",
      GetParam().script.c_str(), s.frames, s.cuts, s.penetratingFrames, s.maxPenetration,
      100.0 * bad, s.judgedFrames, s.unseenFrames, s.insideFrames, s.closeFrames, s.longestBadShot,
      s.nonFiniteValues);
  EXPECT_EQ(s.frames, 3601);
  EXPECT_EQ(s.nonFiniteValues, 0);
  EXPECT_EQ(s.cuts, 0);
  EXPECT_EQ(s.penetratingFrames, 0);
  EXPECT_GT(s.judgedFrames, 1000);
  EXPECT_LE(bad, GetParam().maxBadShots) << "the camera issue's bound is 0.02";
  if (script.levelGround) {
    // A model on the ground plane: the player walks off it and on beside it, never below.
    const render::SceneData level =
        loadLevelFile(script.level, script.levelUpAxis == UpAxis::Z,
                      static_cast<float>(script.levelScale), TextureLoading::Skip);
    const float ground = groundHeightUnder(level);
    const Eigen::Vector3f centre = 0.5f * (level.boundsMin + level.boundsMax);
    std::istringstream csv(test::slurp(dir / "run" / "telemetry.csv"));
    std::string line;
    std::getline(csv, line);  // the header: frame,time,mode,player_x,player_y,player_z,...
    float lowest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
    int onGround = 0, rows = 0;
    while (std::getline(csv, line)) {
      float x = 0, y = 0, z = 0;
      ASSERT_EQ(std::sscanf(line.c_str(), "%*[^,],%*[^,],%*[^,],%f,%f,%f", &x, &y, &z), 3) << line;
      ++rows;
      lowest = std::min(lowest, y);
      if (y < ground + 0.1f) ++onGround;
      farthest = std::max(farthest, std::hypot(x - centre.x(), z - centre.z()));
    }
    std::printf(
        "  on the ground plane (y %.2f m) %.1f %% of %d frames, lowest feet %.3f m, "
        "farthest %.1f m from the model's centre\n",
        ground, 100.0 * onGround / std::max(rows, 1), rows, lowest, farthest);
    EXPECT_EQ(rows, s.frames);
    EXPECT_GE(lowest, ground - 0.02f) << "the player fell through the ground plane";
    EXPECT_GT(onGround, 0) << "the player never left the model: the ground went untried";
  }
  // GAMECAM_CORPUS_KEEP=1 keeps the script and its run, to render moments of it (gamecam play
  // DIR/random.yaml --shots-at ...).
  if (std::getenv("GAMECAM_CORPUS_KEEP")) {
    std::printf("  kept: %s\n", dir.string().c_str());
  } else {
    fs::remove_all(dir);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusRandomPlay,
                         testing::Values(Walkable{"corpus/alpine-1", 0.02},
                                         Walkable{"corpus/street-1", 0.02}, Walkable{"house", 0.02},
                                         Walkable{"corpus/box_textured", 0.02},
                                         Walkable{"corpus/box_fbx", 0.02, 17}));

}  // namespace
}  // namespace gamecam::game
