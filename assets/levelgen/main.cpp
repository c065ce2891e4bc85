// levelgen: writes the gamecam levels (Wavefront OBJ + MTL) into a folder.
//   levelgen --out DIR [LEVEL...]       write every level (or the named ones) into DIR
//   levelgen --random SEED [--out DIR]  write the random level of SEED as random_<SEED>.obj|mtl
//   levelgen --list                     print the level names
//   levelgen --help
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <gamecam/levelgen/levels.h>
#include <gamecam/levelgen/random_level.h>

namespace {

constexpr const char* kUsage =
    "usage: levelgen --out DIR [LEVEL...]\n"
    "       levelgen --random SEED [--out DIR]\n"
    "       levelgen --list\n"
    "Writes each level (default: all) as DIR/<level>.obj and DIR/<level>.mtl.\n"
    "The committed levels are regenerated with: levelgen --out assets/levels\n"
    "--random SEED writes the procedural courtyard of SEED (a whole number 0..2^64-1) as\n"
    "DIR/random_<SEED>.obj and .mtl (DIR default: the current folder); the same seed gives the\n"
    "same bytes on every machine. Its header lists the spawn points (feet position, yaw).\n";

/// Writes `text` to `path` through a temporary file and a rename, so a reader never sees half
/// a file. Returns false (after printing why) on failure.
bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) {
      std::cerr << "levelgen: cannot write " << temporary.string() << ": check that the folder "
                << "exists and is writable\n";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::cerr << "levelgen: cannot rename " << temporary.string() << " to " << path.string() << ": "
              << ec.message() << "\n";
    return false;
  }
  return true;
}

/// A whole decimal number in [0, 2^64); false for anything else.
bool ParseSeed(const std::string& text, std::uint64_t& seed) {
  if (text.empty() || text.size() > 20) return false;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) return false;
    value = value * 10 + digit;
  }
  seed = value;
  return true;
}

/// levelgen --random SEED: writes random_<SEED>.obj|mtl into `out`.
int WriteRandom(std::uint64_t seed, const std::string& out) {
  const gamecam::game::RandomLevel level = gamecam::game::BuildRandomLevel(seed);
  const std::filesystem::path dir(out);
  const std::string name = level.builder.name();
  if (!WriteFile(dir / (name + ".obj"), level.builder.obj()) ||
      !WriteFile(dir / (name + ".mtl"), level.builder.mtl())) {
    return 2;
  }
  std::cout << name << ": " << level.builder.triangleCount() << " triangles, "
            << level.features.size() << " features, " << level.spawns.size() << " spawn points\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> levels;
  std::string randomSeed;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--list") {
      for (const auto& name : gamecam::game::LevelNames()) std::cout << name << "\n";
      return 0;
    }
    if (arg == "--out") {
      if (i + 1 >= argc) {
        std::cerr << "levelgen: --out needs a folder\n" << kUsage;
        return 2;
      }
      out = argv[++i];
      continue;
    }
    if (arg == "--random") {
      if (i + 1 >= argc) {
        std::cerr << "levelgen: --random needs a seed, e.g. --random 7\n" << kUsage;
        return 2;
      }
      randomSeed = argv[++i];
      continue;
    }
    if (!arg.empty() && arg[0] == '-') {
      std::cerr << "levelgen: unknown option " << arg << "\n" << kUsage;
      return 2;
    }
    levels.push_back(arg);
  }
  std::uint64_t seed = 0;
  if (!randomSeed.empty() && !ParseSeed(randomSeed, seed)) {
    std::cerr << "levelgen: --random " << randomSeed
              << ": the seed must be a whole number from 0 to 18446744073709551615\n";
    return 2;
  }
  if (!randomSeed.empty() && !levels.empty()) {
    std::cerr << "levelgen: --random writes one random level; drop the level names\n";
    return 2;
  }
  if (!randomSeed.empty() && out.empty()) out = ".";
  if (out.empty()) {
    std::cerr << "levelgen: give the output folder with --out DIR\n" << kUsage;
    return 2;
  }
  if (levels.empty()) levels = gamecam::game::LevelNames();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "levelgen: cannot create " << out << ": " << ec.message() << "\n";
    return 2;
  }
  if (!randomSeed.empty()) return WriteRandom(seed, out);
  for (const auto& name : levels) {
    try {
      const gamecam::game::LevelBuilder level = gamecam::game::BuildLevel(name);
      const std::filesystem::path dir(out);
      if (!WriteFile(dir / (name + ".obj"), level.obj()) ||
          !WriteFile(dir / (name + ".mtl"), level.mtl())) {
        return 2;
      }
      std::cout << name << ": " << level.triangleCount() << " triangles\n";
    } catch (const std::invalid_argument& e) {
      std::cerr << "levelgen: " << e.what() << "; see levelgen --list\n";
      return 2;
    }
  }
  return 0;
}
