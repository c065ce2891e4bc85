// Writes a glTF 2.0 level of one mesh placed by many nodes: millions of triangles once built
// from a file of a few hundred kilobytes (the level bounds' tests).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gamecam::game::test {

/// Writes `dir`/instanced.gltf (+ instanced.bin): a strip of `trianglesPerMesh` (even)
/// triangles in the XY plane, 1 m per quad, placed by `nodes` nodes 2 m apart along Z.
/// Returns the .gltf's path.
inline std::filesystem::path WriteInstancedGltf(const std::filesystem::path& dir,
                                                std::uint32_t trianglesPerMesh,
                                                std::uint32_t nodes) {
  const std::uint32_t quads = trianglesPerMesh / 2;
  std::vector<float> positions;
  for (std::uint32_t i = 0; i <= quads; ++i) {
    positions.insert(positions.end(), {float(i), 0.0f, 0.0f, float(i), 1.0f, 0.0f});
  }
  std::vector<std::uint32_t> indices;
  for (std::uint32_t q = 0; q < quads; ++q) {
    const std::uint32_t a = 2 * q;
    indices.insert(indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  const std::size_t positionBytes = positions.size() * sizeof(float);
  const std::size_t indexBytes = indices.size() * sizeof(std::uint32_t);
  {
    std::ofstream bin(dir / "instanced.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions.data()),
              static_cast<std::streamsize>(positionBytes));
    bin.write(reinterpret_cast<const char*>(indices.data()),
              static_cast<std::streamsize>(indexBytes));
  }
  std::string children;
  std::string nodeList;
  for (std::uint32_t n = 0; n < nodes; ++n) {
    children += (n ? "," : "") + std::to_string(n + 1);
    nodeList += ",{\"mesh\":0,\"translation\":[0,0," + std::to_string(2 * n) + "]}";
  }
  const std::string gltf =
      "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
      "\"nodes\":[{\"children\":[" +
      children + "]}" + nodeList +
      "],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
      "\"buffers\":[{\"byteLength\":" +
      std::to_string(positionBytes + indexBytes) +
      ",\"uri\":\"instanced.bin\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" +
      std::to_string(positionBytes) +
      "},{\"buffer\":0,\"byteOffset\":" + std::to_string(positionBytes) +
      ",\"byteLength\":" + std::to_string(indexBytes) +
      "}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" +
      std::to_string(positions.size() / 3) + ",\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[" +
      std::to_string(quads) + ",1,0]},{\"bufferView\":1,\"componentType\":5125,\"count\":" +
      std::to_string(indices.size()) + ",\"type\":\"SCALAR\"}]}";
  const std::filesystem::path path = dir / "instanced.gltf";
  std::ofstream(path) << gltf;
  return path;
}

}  // namespace gamecam::game::test
