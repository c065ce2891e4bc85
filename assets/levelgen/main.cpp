// levelgen: writes the gamecam levels (Wavefront OBJ + MTL) into a folder.
//   levelgen --out DIR [LEVEL...]   write every level (or the named ones) into DIR
//   levelgen --list                 print the level names
//   levelgen --help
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

namespace {

constexpr const char* kUsage =
    "usage: levelgen --out DIR [LEVEL...]\n"
    "       levelgen --list\n"
    "Writes each level (default: all) as DIR/<level>.obj and DIR/<level>.mtl.\n"
    "The committed levels are regenerated with: levelgen --out assets/levels\n";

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

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> levels;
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
    if (!arg.empty() && arg[0] == '-') {
      std::cerr << "levelgen: unknown option " << arg << "\n" << kUsage;
      return 2;
    }
    levels.push_back(arg);
  }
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
