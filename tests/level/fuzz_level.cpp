// fuzz_level: libFuzzer target for the level loader. The input is written as a level file
// (.glb when it starts with glTF's magic, .gltf when it starts with '{', else .obj), loaded
// with LoadLevel (assimp, the level bounds, the loader's validation) and, when it loads, built
// into a CollisionWorld and queried once. Any input must give a level or a LevelError;
// anything else (a crash, a sanitizer report, another exception, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include <gamecam/game/collision_world.h>
#include <gamecam/game/level_loader.h>

namespace {

std::string Extension(std::string_view bytes) {
  if (bytes.substr(0, 4) == "glTF") return ".glb";
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && bytes[first] == '{') return ".gltf";
  return ".obj";
}

// One folder per process (libFuzzer's -jobs/-workers run several).
const std::filesystem::path& Folder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path f =
        std::filesystem::temp_directory_path() / ("gamecam_fuzz_level_" + std::to_string(getpid()));
    std::filesystem::create_directories(f);
    std::atexit([] { std::filesystem::remove_all(Folder()); });
    return f;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gamecam::game;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path path = Folder() / ("level" + Extension(bytes));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  LevelLoadOptions options;
  options.textures =
      size > 0 && (data[size - 1] & 1) != 0 ? TextureLoading::Lenient : TextureLoading::Strict;
  options.warn = [](const std::string&) {};  // a lenient load's warnings are not findings
  if (size > 1 && (data[size - 2] & 1) != 0) options.upAxis = UpAxis::Z;
  try {
    const gamecam::render::SceneData scene = LoadLevel(path.string(), options);
    const CollisionWorld world(scene);
    const Eigen::Vector3f centre = (world.boundsMin() + world.boundsMax()) * 0.5f;
    (void)world.sphereContacts(centre, 0.5f);
    (void)world.rayCast(centre, Eigen::Vector3f(0, -1, 0), 100.0f);
  } catch (const LevelError&) {
    // The expected outcome for bad input.
  }
  std::filesystem::remove(path);
  return 0;
}
