// LevelBuilder: closed primitives -> faces -> OBJ/MTL text or SceneData.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <Eigen/Geometry>

#include <gamecam/levelgen/level_builder.h>

namespace gamecam::game {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kQuantum = 1e-4;  // metres: every vertex is a multiple of 0.1 mm

long long Units(double v) { return std::llround(v / kQuantum); }
double Quantize(double v) { return static_cast<double>(Units(v)) * kQuantum; }
Vec3 Quantize(const Vec3& v) { return {Quantize(v.x()), Quantize(v.y()), Quantize(v.z())}; }

/// Fixed-point text of a value in units of 10^-decimals, without locale or "-0".
std::string Fixed(double value, int decimals) {
  long long scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const long long n = std::llround(value * static_cast<double>(scale));
  const long long a = n < 0 ? -n : n;
  std::string frac = std::to_string(a % scale);
  frac.insert(0, static_cast<std::size_t>(decimals) - frac.size(), '0');
  return (n < 0 ? "-" : "") + std::to_string(a / scale) + (decimals > 0 ? "." + frac : "");
}

/// Newell's normal of a planar polygon, unit length (zero for a degenerate one).
Vec3 PolygonNormal(const std::vector<Vec3>& v) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3& p = v[i];
    const Vec3& q = v[(i + 1) % v.size()];
    n.x() += (p.y() - q.y()) * (p.z() + q.z());
    n.y() += (p.z() - q.z()) * (p.x() + q.x());
    n.z() += (p.x() - q.x()) * (p.y() + q.y());
  }
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

std::tuple<long long, long long, long long> Key(const Vec3& v) {
  return {Units(v.x()), Units(v.y()), Units(v.z())};
}

}  // namespace

LevelBuilder::LevelBuilder(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {
  objects_.push_back("level");
}

int LevelBuilder::material(const std::string& name, const Eigen::Vector3d& rgb) {
  for (std::size_t i = 0; i < materials_.size(); ++i) {
    if (materials_[i].name == name) return static_cast<int>(i);
  }
  materials_.push_back({name, rgb});
  return static_cast<int>(materials_.size()) - 1;
}

void LevelBuilder::object(const std::string& name) {
  // Reuse an object of the same name so an object's faces stay together in the file.
  objects_.push_back(name);
}

void LevelBuilder::landmark(const std::string& name, const Eigen::Vector3d& position,
                            const std::string& note) {
  landmarks_.push_back({name, position, note});
}

std::vector<double> LevelBuilder::splits(double length, double tile) const {
  const double cell = tile > 0 ? tile : maxCell_;
  int n = 1;
  if (cell > 0) n = std::max(1, static_cast<int>(std::ceil(length / cell - 1e-9)));
  std::vector<double> s(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) s[static_cast<std::size_t>(i)] = length * i / n;
  return s;
}

void LevelBuilder::addFace(std::vector<Eigen::Vector3d> vertices, int material) {
  for (auto& v : vertices) v = Quantize(v);
  if (material < 0 || material >= static_cast<int>(materials_.size())) {
    throw std::logic_error("LevelBuilder: unknown material index " + std::to_string(material));
  }
  faces_.push_back({std::move(vertices), material, static_cast<int>(objects_.size()) - 1});
}

LevelBuilder::Frame LevelBuilder::HorizontalFrame(const Eigen::Vector3d& origin,
                                                  const Eigen::Vector2d& direction) {
  const Eigen::Vector2d d = direction.normalized();
  Frame f;
  f.origin = origin;
  f.ex = Vec3(d.x(), 0, d.y());
  f.ey = Vec3::UnitY();
  f.ez = f.ex.cross(f.ey);
  return f;
}

void LevelBuilder::block(const Frame& f, const Eigen::Vector3d& size, const std::vector<double>& sa,
                         const std::vector<double>& sb, const std::vector<double>& sc, int material,
                         int topChecker, double tile) {
  auto point = [&f](double a, double b, double c) {
    return Vec3(f.origin + a * f.ex + b * f.ey + c * f.ez);
  };
  // One face: `fixed` selects the constant local axis and its value; (s, t) are the other
  // two axes in the order whose cross product is the outward normal.
  enum Axis { A, B, C };
  auto face = [&](Axis fixedAxis, double fixedValue, Axis sAxis, const std::vector<double>& ss,
                  Axis tAxis, const std::vector<double>& ts, bool checker) {
    for (std::size_t i = 0; i + 1 < ss.size(); ++i) {
      for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
        std::vector<Vec3> quad;
        const double sv[4] = {ss[i], ss[i + 1], ss[i + 1], ss[i]};
        const double tv[4] = {ts[j], ts[j], ts[j + 1], ts[j + 1]};
        for (int k = 0; k < 4; ++k) {
          double l[3] = {0, 0, 0};
          l[fixedAxis] = fixedValue;
          l[sAxis] = sv[k];
          l[tAxis] = tv[k];
          quad.push_back(point(l[0], l[1], l[2]));
        }
        int m = material;
        if (checker) {
          const Vec3 centre = (quad[0] + quad[2]) / 2;
          const long long cx = static_cast<long long>(std::floor(centre.x() / tile + 1e-9));
          const long long cz = static_cast<long long>(std::floor(centre.z() / tile + 1e-9));
          if (((cx + cz) % 2 + 2) % 2 == 1) m = topChecker;
        }
        addFace(std::move(quad), m);
      }
    }
  };
  face(A, size.x(), B, sb, C, sc, false);            // +a: ey x ez = ex
  face(A, 0, C, sc, B, sb, false);                   // -a
  face(B, size.y(), C, sc, A, sa, topChecker >= 0);  // +b (top)
  face(B, 0, A, sa, C, sc, false);                   // -b
  face(C, size.z(), A, sa, B, sb, false);            // +c
  face(C, 0, B, sb, A, sa, false);                   // -c
}

void LevelBuilder::box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int material) {
  const Vec3 size = hi - lo;
  if (!(size.array() > 0).all()) throw std::logic_error("LevelBuilder::box: empty box");
  Frame f{lo, Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  block(f, size, splits(size.x(), 0), splits(size.y(), 0), splits(size.z(), 0), material, -1, 0);
}

void LevelBuilder::checkerSlab(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tile,
                               int a, int b) {
  const Vec3 size = hi - lo;
  if (!(size.array() > 0).all() || !(tile > 0)) {
    throw std::logic_error("LevelBuilder::checkerSlab: empty slab or tile");
  }
  // Split on the tile lines, and finer (a whole number of cells per tile) for dense levels.
  double cell = tile;
  if (maxCell_ > 0 && maxCell_ < tile) cell = tile / std::ceil(tile / maxCell_ - 1e-9);
  Frame f{lo, Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  block(f, size, splits(size.x(), cell), splits(size.y(), 0), splits(size.z(), cell), a, b, tile);
}

void LevelBuilder::wall(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double thickness,
                        double y0, double y1, int material) {
  const double length = (to - from).norm();
  if (!(length > 0) || !(thickness > 0) || !(y1 > y0)) {
    throw std::logic_error("LevelBuilder::wall: empty wall");
  }
  Frame f = HorizontalFrame(Vec3(from.x(), y0, from.y()), to - from);
  f.origin -= f.ez * (thickness / 2);
  const Vec3 size(length, y1 - y0, thickness);
  block(f, size, splits(size.x(), 0), splits(size.y(), 0), splits(size.z(), 0), material, -1, 0);
}

void LevelBuilder::stairs(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction,
                          double width, int steps, double rise, double tread, int material) {
  const Frame base = HorizontalFrame(foot, direction);
  for (int i = 0; i < steps; ++i) {
    Frame f = base;
    f.origin = foot + base.ex * (i * tread) - base.ez * (width / 2);
    const Vec3 size(tread, (i + 1) * rise, width);
    block(f, size, splits(size.x(), 0), splits(size.y(), 0), splits(size.z(), 0), material, -1, 0);
  }
}

void LevelBuilder::ramp(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
                        double length, double height, int material) {
  const Frame f = HorizontalFrame(foot, direction);
  auto p = [&](double a, double b, double c) {
    return Vec3(foot + a * f.ex + b * f.ey + (c - width / 2) * f.ez);
  };
  const double L = length, H = height, W = width;
  const Vec3 a0 = p(0, 0, 0), a1 = p(L, 0, 0), a2 = p(L, H, 0);
  const Vec3 c0 = p(0, 0, W), c1 = p(L, 0, W), c2 = p(L, H, W);
  addFace({a0, a1, c1, c0}, material);  // bottom
  addFace({a1, a2, c2, c1}, material);  // high end
  addFace({a0, c0, c2, a2}, material);  // slope
  addFace({a0, a2, a1}, material);      // side c = 0
  addFace({c0, c1, c2}, material);      // side c = W
}

void LevelBuilder::pillar(double x, double z, double y0, double y1, double radius, int segments,
                          int material) {
  if (segments < 3 || !(radius > 0) || !(y1 > y0)) {
    throw std::logic_error("LevelBuilder::pillar: bad pillar");
  }
  const std::vector<double> ys = splits(y1 - y0, 0);
  auto ring = [&](int k, double y) {
    const double angle = 2.0 * M_PI * (k % segments) / segments;
    return Vec3(x + radius * std::cos(angle), y, z + radius * std::sin(angle));
  };
  for (int k = 0; k < segments; ++k) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double ya = y0 + ys[j], yb = y0 + ys[j + 1];
      addFace({ring(k, ya), ring(k, yb), ring(k + 1, yb), ring(k + 1, ya)}, material);
    }
  }
  const Vec3 top(x, y1, z), bottom(x, y0, z);
  for (int k = 0; k < segments; ++k) {
    addFace({top, ring(k + 1, y1), ring(k, y1)}, material);
    addFace({bottom, ring(k, y0), ring(k + 1, y0)}, material);
  }
}

std::size_t LevelBuilder::triangleCount() const {
  std::size_t n = 0;
  for (const Face& f : faces_) n += f.vertices.size() - 2;
  return n;
}

std::map<std::string, double> LevelBuilder::signedVolumes() const {
  std::map<std::string, double> volumes;
  for (const Face& f : faces_) {
    double v = 0;
    for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      v += f.vertices[0].dot(f.vertices[i].cross(f.vertices[i + 1])) / 6.0;
    }
    volumes[objects_[static_cast<std::size_t>(f.object)]] += v;
  }
  return volumes;
}

namespace {

/// Faces in file order: by object (first appearance of its name), then material (first use in
/// that object), then insertion order.
template <typename FaceT>
std::vector<std::vector<std::pair<int, std::vector<const FaceT*>>>> Grouped(
    const std::vector<FaceT>& faces, const std::vector<std::string>& objects,
    std::vector<std::string>* names) {
  std::vector<std::vector<std::pair<int, std::vector<const FaceT*>>>> groups;
  std::map<std::string, std::size_t> objectSlot;
  for (const FaceT& f : faces) {
    const std::string& name = objects[static_cast<std::size_t>(f.object)];
    auto it = objectSlot.find(name);
    if (it == objectSlot.end()) {
      it = objectSlot.emplace(name, groups.size()).first;
      groups.emplace_back();
      names->push_back(name);
    }
    auto& byMaterial = groups[it->second];
    auto m = std::find_if(byMaterial.begin(), byMaterial.end(),
                          [&f](const auto& g) { return g.first == f.material; });
    if (m == byMaterial.end()) {
      byMaterial.push_back({f.material, {}});
      m = byMaterial.end() - 1;
    }
    m->second.push_back(&f);
  }
  return groups;
}

}  // namespace

std::string LevelBuilder::obj() const {
  std::vector<std::string> names;
  const auto groups = Grouped(faces_, objects_, &names);

  std::map<std::tuple<long long, long long, long long>, int> positionIndex, normalIndex;
  std::string vs, vns, body;
  std::size_t triangles = 0;
  for (std::size_t o = 0; o < groups.size(); ++o) {
    body += "o " + names[o] + "\n";
    for (const auto& [material, faces] : groups[o]) {
      body += "usemtl " + materials_[static_cast<std::size_t>(material)].name + "\n";
      for (const Face* f : faces) {
        const Vec3 n = PolygonNormal(f->vertices);
        const auto nk = Key(n);
        auto ni = normalIndex.find(nk);
        if (ni == normalIndex.end()) {
          ni = normalIndex.emplace(nk, static_cast<int>(normalIndex.size()) + 1).first;
          vns += "vn " + Fixed(n.x(), 4) + " " + Fixed(n.y(), 4) + " " + Fixed(n.z(), 4) + "\n";
        }
        body += "f";
        for (const Vec3& v : f->vertices) {
          const auto pk = Key(v);
          auto pi = positionIndex.find(pk);
          if (pi == positionIndex.end()) {
            pi = positionIndex.emplace(pk, static_cast<int>(positionIndex.size()) + 1).first;
            vs += "v " + Fixed(v.x(), 4) + " " + Fixed(v.y(), 4) + " " + Fixed(v.z(), 4) + "\n";
          }
          body += " " + std::to_string(pi->second) + "//" + std::to_string(ni->second);
        }
        body += "\n";
        triangles += f->vertices.size() - 2;
      }
    }
  }

  std::string header;
  header += "# " + name_ + ".obj: " + description_ + "\n";
  header +=
      "# Generated by assets/levelgen (CMake target levelgen). Do not edit; regenerate with\n";
  header += "#   " + regenerate_ + "\n";
  header += "# Metres, +Y up, right-handed; faces counter-clockwise seen from outside.\n";
  header += "# " + std::to_string(triangles) + " triangles, " +
            std::to_string(positionIndex.size()) + " vertices, " +
            std::to_string(materials_.size()) + " materials.\n";
  if (!landmarks_.empty()) {
    header += "# Landmarks (x y z):\n";
    for (const Landmark& l : landmarks_) {
      header += "#   " + l.name + " (" + Fixed(l.position.x(), 2) + ", " +
                Fixed(l.position.y(), 2) + ", " + Fixed(l.position.z(), 2) + "): " + l.note + "\n";
    }
  }
  header += "mtllib " + name_ + ".mtl\n";
  return header + vs + vns + body;
}

std::string LevelBuilder::mtl() const {
  std::string out = "# " + name_ + ".mtl: materials of " + name_ +
                    ".obj (generated by assets/levelgen; do not edit)\n";
  for (const Material& m : materials_) {
    out += "\nnewmtl " + m.name + "\n";
    out += "Ka 0.0000 0.0000 0.0000\n";
    out +=
        "Kd " + Fixed(m.rgb.x(), 4) + " " + Fixed(m.rgb.y(), 4) + " " + Fixed(m.rgb.z(), 4) + "\n";
    out += "Ks 0.0000 0.0000 0.0000\n";
    out += "d 1.0000\n";
    out += "illum 1\n";
  }
  return out;
}

render::SceneData LevelBuilder::toSceneData() const {
  std::vector<std::string> names;
  const auto groups = Grouped(faces_, objects_, &names);
  render::SceneData scene;
  for (const Material& m : materials_) {
    render::Material material;
    material.name = m.name;
    material.baseColor =
        Eigen::Vector4f(static_cast<float>(m.rgb.x()), static_cast<float>(m.rgb.y()),
                        static_cast<float>(m.rgb.z()), 1.0f);
    scene.materials.push_back(material);
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (std::size_t o = 0; o < groups.size(); ++o) {
    for (const auto& [material, faces] : groups[o]) {
      render::MeshData mesh;
      mesh.name = names[o];
      mesh.materialIndex = material;
      for (const Face* f : faces) {
        const Eigen::Vector3f n = PolygonNormal(f->vertices).cast<float>();
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (const Vec3& v : f->vertices) {
          mesh.positions.push_back(v.cast<float>());
          mesh.normals.push_back(n);
          lo = lo.cwiseMin(mesh.positions.back());
          hi = hi.cwiseMax(mesh.positions.back());
        }
        for (std::uint32_t k = 1; k + 1 < f->vertices.size(); ++k) {
          mesh.indices.insert(mesh.indices.end(), {first, first + k, first + k + 1});
        }
      }
      scene.meshes.push_back(std::move(mesh));
    }
  }
  if (!scene.meshes.empty()) {
    scene.boundsMin = lo;
    scene.boundsMax = hi;
  }
  return scene;
}

}  // namespace gamecam::game
