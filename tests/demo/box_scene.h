// Test helper: a SceneData made of closed, outward-wound axis-aligned boxes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <gamecam/render/scene_data.h>

namespace gamecam::test {

/// Adds a closed box [lo, hi] (12 triangles, outward normals) as one mesh.
inline void addBox(render::SceneData& scene, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  if (scene.materials.empty()) scene.materials.push_back(render::Material{});
  render::MeshData m;
  m.name = "box" + std::to_string(scene.meshes.size());
  const Eigen::Vector3f c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()},
                                {hi.x(), hi.y(), lo.z()}, {lo.x(), hi.y(), lo.z()},
                                {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                                {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  // each face: 4 corners counter-clockwise seen from outside
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3},
                           {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}};
  for (const auto& f : faces) {
    const Eigen::Vector3f n = (c[f[1]] - c[f[0]]).cross(c[f[2]] - c[f[0]]).normalized();
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      m.positions.push_back(c[f[k]]);
      m.normals.push_back(n);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  scene.meshes.push_back(std::move(m));
  scene.boundsMin = scene.boundsMin.cwiseMin(lo);
  scene.boundsMax = scene.boundsMax.cwiseMax(hi);
}

}  // namespace gamecam::test
