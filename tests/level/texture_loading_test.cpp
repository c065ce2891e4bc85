// Textures as real levels carry them: missing or unreadable ones warn once per file and the
// surface keeps its colour (strict: a LevelError), --no-render's Skip reads none, and the
// formats beyond PNG/JPEG (SGI RGB, DDS uncompressed and BC1-BC3) decode to the right pixels.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <gamecam/game/level_loader.h>

#include "test_paths.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

const fs::path kTextures = fs::path(kTestData) / "textures";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gamecam_texture_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

/// A textured 1 x 1 m quad, quad.obj, with one material per entry of `textures` (material
/// mN uses textures[N], a file name next to the model), one triangle pair per material.
fs::path WriteQuads(const fs::path& dir, const std::vector<std::string>& textures) {
  std::string obj = "mtllib quad.mtl\n", mtl;
  for (std::size_t i = 0; i < textures.size(); ++i) {
    const std::string x = std::to_string(i * 2);
    obj += "v " + x + " 0 0\nv " + x + ".5 0 0\nv " + x + ".5 0 -1\nv " + x + " 0 -1\n";
  }
  obj += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  for (std::size_t i = 0; i < textures.size(); ++i) {
    const std::string m = "m" + std::to_string(i);
    mtl += "newmtl " + m + "\nKd 0.8 0.4 0.2\nmap_Kd " + textures[i] + "\n";
    const int b = static_cast<int>(i) * 4;
    auto v = [&](int k, int t) { return std::to_string(b + k) + "/" + std::to_string(t); };
    obj += "usemtl " + m + "\nf " + v(1, 1) + " " + v(2, 2) + " " + v(3, 3) + "\nf " + v(1, 1) +
           " " + v(3, 3) + " " + v(4, 4) + "\n";
  }
  WriteFile(dir / "quad.obj", obj);
  WriteFile(dir / "quad.mtl", mtl);
  return dir / "quad.obj";
}

struct Loaded {
  render::SceneData scene;
  std::vector<std::string> warnings;
};

Loaded Load(const fs::path& model, TextureLoading mode = TextureLoading::Lenient) {
  Loaded out;
  LevelLoadOptions options;
  options.textures = mode;
  options.warn = [&out](const std::string& m) { out.warnings.push_back(m); };
  out.scene = LoadLevel(model.string(), options);
  return out;
}

/// The texture of the material named `name`, or nullptr.
const render::Image* TextureOf(const render::SceneData& scene, const std::string& name) {
  for (const auto& m : scene.materials) {
    if (m.name == name && m.textureIndex >= 0) {
      return &scene.textures[static_cast<std::size_t>(m.textureIndex)];
    }
  }
  return nullptr;
}

/// A 32 x 16 RGBA picture, row 0 at the top: red across, green down, blue in a checker, alpha
/// falling down the rows.
render::Image Pattern() {
  render::Image image;
  image.width = 32;
  image.height = 16;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      image.rgba.push_back(static_cast<std::uint8_t>(x * 8));
      image.rgba.push_back(static_cast<std::uint8_t>(y * 16));
      image.rgba.push_back(((x / 4 + y / 4) % 2) ? 230 : 20);
      image.rgba.push_back(static_cast<std::uint8_t>(255 - y * 10));
    }
  }
  return image;
}

void Put16(std::string& s, unsigned v) {
  s += char(v >> 8);
  s += char(v & 0xff);
}
void Put32BigEndian(std::string& s, unsigned v) {
  Put16(s, v >> 16);
  Put16(s, v & 0xffff);
}
void Put32(std::string& s, unsigned v) {
  for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xff);
}

/// `image` as an uncompressed SGI RGBA file (the 512-byte header, then one plane per channel,
/// rows bottom-up): a test fixture written by hand, read by FreeImage.
std::string SgiFile(const render::Image& image) {
  std::string s;
  Put16(s, 474);  // magic
  s += char(0);   // storage: verbatim
  s += char(1);   // bytes per channel
  Put16(s, 3);    // dimension
  Put16(s, unsigned(image.width));
  Put16(s, unsigned(image.height));
  Put16(s, 4);  // channels
  Put32BigEndian(s, 0);
  Put32BigEndian(s, 255);
  s.resize(512, '\0');
  for (int c = 0; c < 4; ++c) {
    for (int y = image.height - 1; y >= 0; --y) {
      for (int x = 0; x < image.width; ++x) {
        s += char(image.rgba[(std::size_t(y) * image.width + x) * 4 + c]);
      }
    }
  }
  return s;
}

/// `image` as an uncompressed 32-bit DDS (A8R8G8B8, rows top-down): a hand-written fixture.
std::string DdsFile(const render::Image& image) {
  std::string s = "DDS ";
  Put32(s, 124);
  Put32(s, 0x100F);  // caps, height, width, pitch, pixel format
  Put32(s, unsigned(image.height));
  Put32(s, unsigned(image.width));
  Put32(s, unsigned(image.width) * 4);
  for (int i = 0; i < 13; ++i) Put32(s, 0);  // depth, mip count, reserved[11]
  Put32(s, 32);
  Put32(s, 0x41);  // RGB with alpha
  Put32(s, 0);
  Put32(s, 32);
  for (unsigned mask : {0x00ff0000u, 0x0000ff00u, 0x000000ffu, 0xff000000u}) Put32(s, mask);
  Put32(s, 0x1000);                         // texture
  for (int i = 0; i < 4; ++i) Put32(s, 0);  // caps2-4, reserved
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    s += char(image.rgba[i + 2]);
    s += char(image.rgba[i + 1]);
    s += char(image.rgba[i + 0]);
    s += char(image.rgba[i + 3]);
  }
  return s;
}

/// Mean and largest absolute channel difference over the first `channels` channels; with 3,
/// only where `a` is opaque (BC1's 1-bit alpha makes a pixel transparent black).
std::array<double, 2> Difference(const render::Image& a, const render::Image& b, int channels) {
  double sum = 0, largest = 0, count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    if (channels == 3 && a.rgba[i + 3] != 255) continue;
    count += channels;
    for (int c = 0; c < channels; ++c) {
      const double d = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      sum += d;
      largest = std::max(largest, d);
    }
  }
  return {count > 0 ? sum / count : 1e9, largest};
}

TEST(TextureLoading, AMissingTextureIsOneWarningPerFileAndTheSurfaceKeepsItsColour) {
  const fs::path dir = TempDir("missing");
  fs::copy_file(kTextures / "pattern.png", dir / "pattern.png");
  const fs::path model = WriteQuads(dir, {"ERROR", "pattern.png", "ERROR", "gone.rgb"});
  const Loaded l = Load(model);
  ASSERT_EQ(l.warnings.size(), 2u) << "one per missing file, not per material";
  EXPECT_THAT(l.warnings[0], HasSubstr(model.string()));
  EXPECT_THAT(l.warnings[0], HasSubstr("material 'm0'"));
  EXPECT_THAT(l.warnings[0], HasSubstr("'" + (dir / "ERROR").string() + "'"));
  EXPECT_THAT(l.warnings[0], HasSubstr("not found"));
  EXPECT_THAT(l.warnings[0], HasSubstr("drawn in the material's colour"));
  EXPECT_THAT(l.warnings[1], HasSubstr("material 'm3'"));
  EXPECT_THAT(l.warnings[1], HasSubstr("gone.rgb"));
  ASSERT_EQ(l.scene.textures.size(), 1u);
  EXPECT_EQ(TextureOf(l.scene, "m0"), nullptr);
  ASSERT_NE(TextureOf(l.scene, "m1"), nullptr);
  for (const auto& m : l.scene.materials) {
    if (m.name == "m0") {
      EXPECT_NEAR(m.baseColor.x(), 0.8f, 1e-6f);
    }
  }
  fs::remove_all(dir);
}

TEST(TextureLoading, StrictTurnsTheWarningIntoAnErrorNamingTheFix) {
  const fs::path dir = TempDir("strict");
  const fs::path model = WriteQuads(dir, {"ERROR"});
  try {
    Load(model, TextureLoading::Strict);
    FAIL() << "did not throw";
  } catch (const LevelError& e) {
    EXPECT_THAT(e.what(), HasSubstr(model.string()));
    EXPECT_THAT(e.what(), HasSubstr("material 'm0'"));
    EXPECT_THAT(e.what(), HasSubstr("not found"));
    EXPECT_THAT(e.what(), HasSubstr("strict_assets"));
  }
  fs::remove_all(dir);
}

TEST(TextureLoading, AnUnreadableFormatWarnsWithBothDecodersReasons) {
  const fs::path dir = TempDir("unreadable");
  // A KTX 1 identifier and nothing a decoder can use: no Debian library reads KTX.
  WriteFile(dir / "grass.ktx", std::string("\xABKTX 11\xBB\r\n\x1A\n", 12) + std::string(64, 'x'));
  WriteFile(dir / "broken.png", std::string("\x89PNG\r\n\x1A\n", 8) + std::string(40, '\0'));
  const fs::path model = WriteQuads(dir, {"grass.ktx", "broken.png"});
  const Loaded l = Load(model);
  ASSERT_EQ(l.warnings.size(), 2u);
  EXPECT_THAT(l.warnings[0], HasSubstr("grass.ktx' cannot be decoded"));
  EXPECT_THAT(l.warnings[0], HasSubstr("stb_image"));
  EXPECT_THAT(l.warnings[0], HasSubstr("FreeImage"));
  EXPECT_THAT(l.warnings[0], HasSubstr("convert it to PNG"));
  EXPECT_THAT(l.warnings[1], HasSubstr("broken.png' cannot be decoded"));
  EXPECT_TRUE(l.scene.textures.empty());
  EXPECT_THROW(Load(model, TextureLoading::Strict), LevelError);
  fs::remove_all(dir);
}

TEST(TextureLoading, SkipReadsNoTextureAndWarnsOfNone) {
  const fs::path dir = TempDir("skip");
  fs::copy_file(kTextures / "pattern.png", dir / "pattern.png");
  const fs::path model = WriteQuads(dir, {"pattern.png", "ERROR"});
  const Loaded l = Load(model, TextureLoading::Skip);
  EXPECT_TRUE(l.warnings.empty());
  EXPECT_TRUE(l.scene.textures.empty());
  for (const auto& m : l.scene.materials) EXPECT_EQ(m.textureIndex, -1) << m.name;
  EXPECT_EQ(l.scene.meshes.size(), 2u) << "the geometry is all there";
  fs::remove_all(dir);
}

TEST(TextureFormats, SgiRgbAndUncompressedDdsDecodeToTheirExactPixels) {
  const fs::path dir = TempDir("lossless");
  const render::Image pattern = Pattern();
  WriteFile(dir / "pattern.rgb", SgiFile(pattern));
  WriteFile(dir / "pattern.dds", DdsFile(pattern));
  const Loaded l = Load(WriteQuads(dir, {"pattern.rgb", "pattern.dds"}));
  EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
  for (const char* material : {"m0", "m1"}) {
    const render::Image* image = TextureOf(l.scene, material);
    ASSERT_NE(image, nullptr) << material;
    EXPECT_EQ(image->width, pattern.width) << material;
    EXPECT_EQ(image->height, pattern.height) << material;
    EXPECT_EQ(image->rgba, pattern.rgba) << material << ": rows top-down, RGBA order";
  }
  fs::remove_all(dir);
}

TEST(TextureFormats, BlockCompressedDdsDecodesCloseToItsSource) {
  // pattern_bc1/2/3.dds: pattern.png block-compressed by DevIL's encoder (data/README.md).
  const fs::path dir = TempDir("bc");
  std::vector<std::string> files;
  for (const char* f : {"pattern.png", "pattern_bc1.dds", "pattern_bc2.dds", "pattern_bc3.dds"}) {
    files.push_back((kTextures / f).string());
  }
  const Loaded l = Load(WriteQuads(dir, files));
  EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
  const render::Image* source = TextureOf(l.scene, "m0");
  ASSERT_NE(source, nullptr);
  ASSERT_EQ(source->width, 64);
  EXPECT_EQ(source->rgba[3], 255) << "opaque at the top row";
  for (int k = 1; k <= 3; ++k) {
    const render::Image* bc = TextureOf(l.scene, "m" + std::to_string(k));
    ASSERT_NE(bc, nullptr) << "BC" << k;
    ASSERT_EQ(bc->width, source->width);
    ASSERT_EQ(bc->height, source->height);
    // BC1 keeps 1-bit alpha: colour only, where opaque (the upper half at least, where the
    // source's alpha is over 160). 4x4 blocks of two 5:6:5 end points: a few levels off.
    if (k == 1) {
      EXPECT_EQ(bc->rgba[(31 * 64 + 5) * 4 + 3], 255) << "BC1 opaque where the source is";
    }
    const auto [mean, largest] = Difference(*bc, *source, k == 1 ? 3 : 4);
    EXPECT_LT(mean, 4.0) << "BC" << k;
    EXPECT_LT(largest, 40.0) << "BC" << k;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gamecam::game
