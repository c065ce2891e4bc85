// LevelBuilder: assembles a level from closed, outward-facing primitives (boxes, walls, stairs,
// ramps, pillars) with named materials, and writes it as Wavefront OBJ + MTL text or as
// render::SceneData.
//
// Every primitive is a closed solid whose faces are wound counter-clockwise seen from outside
// (normals point out), so the collision world's inside test works on it. Vertices are rounded
// to 0.1 mm when they are made, so the OBJ text and toSceneData() hold the same numbers and the
// output is byte-for-byte reproducible (integer formatting, no locale, no time stamps).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// A named point of interest, written into the OBJ header and documented in assets/README.md.
struct Landmark {
  std::string name;          ///< e.g. "spawn", "brink"
  Eigen::Vector3d position;  ///< metres
  std::string note;          ///< what happens there
};

/// Builds one level; see the file comment.
class LevelBuilder {
 public:
  /// `name` is the file stem (tour -> tour.obj, tour.mtl); `description` goes into the header.
  LevelBuilder(std::string name, std::string description);

  /// Faces longer than `metres` are split into a grid (0: never). For dense benchmark levels.
  void setMaxCellSize(double metres) { maxCell_ = metres; }
  /// The command the OBJ header says regenerates the file (default: the committed levels').
  void setRegenerateCommand(std::string command) { regenerate_ = std::move(command); }

  /// Declares (or finds) a material; returns its index. rgb in [0, 1] (written as MTL Kd).
  int material(const std::string& name, const Eigen::Vector3d& rgb);
  /// Starts a named object (an OBJ `o` group); primitives until the next call belong to it.
  void object(const std::string& name);
  void landmark(const std::string& name, const Eigen::Vector3d& position, const std::string& note);

  /// Axis-aligned box [lo, hi].
  void box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int material);
  /// Axis-aligned slab whose top is a checkerboard of `tile`-metre squares in materials a and b
  /// starting at lo (whose size should be a whole number of tiles); every face is split on the
  /// same tile lines, so the faces meet without T-junctions.
  void checkerSlab(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tile, int a, int b);
  /// A straight wall of `thickness` along the horizontal segment from -> to (centre line), from
  /// height y0 to y1. Any direction, so walls can meet at any angle.
  void wall(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double thickness, double y0,
            double y1, int material);
  /// A flight of `steps` steps rising `rise` each over `tread` each along horizontal unit
  /// `direction`, starting at `foot` (the middle of the first step's front edge, on the floor
  /// height foot.y), `width` wide. Built as one closed column per step.
  void stairs(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
              int steps, double rise, double tread, int material);
  /// A wedge rising from height foot.y at `foot` (middle of its low edge) to foot.y + height
  /// at `length` along horizontal unit `direction`, `width` wide.
  void ramp(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
            double length, double height, int material);
  /// A vertical cylinder (regular `segments`-gon prism) centred on (x, z) from y0 to y1.
  void pillar(double x, double z, double y0, double y1, double radius, int segments, int material);

  /// The OBJ text (references `<name>.mtl`).
  std::string obj() const;
  /// The MTL text.
  std::string mtl() const;
  /// The same geometry as the OBJ, as scene data: one mesh per (object, material), flat unit
  /// normals, no uvs, bounds filled.
  render::SceneData toSceneData() const;

  const std::string& name() const { return name_; }
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  std::size_t triangleCount() const;
  /// Sum over the faces of each object of the signed volume (divergence theorem): the volume
  /// of its solids when every primitive is closed and wound outward; negative if inverted.
  std::map<std::string, double> signedVolumes() const;

 private:
  struct Face {
    std::vector<Eigen::Vector3d> vertices;  // 3 or 4, counter-clockwise from outside
    int material;
    int object;
  };
  struct Material {
    std::string name;
    Eigen::Vector3d rgb;
  };
  /// A right-handed frame: local (a, b, c) -> origin + a ex + b ey + c ez, ey = +Y.
  struct Frame {
    Eigen::Vector3d origin, ex, ey, ez;
  };

  void block(const Frame& frame, const Eigen::Vector3d& size, const std::vector<double>& sa,
             const std::vector<double>& sb, const std::vector<double>& sc, int material,
             int topChecker, double tile);
  std::vector<double> splits(double length, double tile) const;
  void addFace(std::vector<Eigen::Vector3d> vertices, int material);
  static Frame HorizontalFrame(const Eigen::Vector3d& origin, const Eigen::Vector2d& direction);

  std::string name_, description_;
  std::string regenerate_ = "levelgen --out assets/levels";
  double maxCell_ = 0;
  std::vector<Material> materials_;
  std::vector<std::string> objects_;
  std::vector<Face> faces_;
  std::vector<Landmark> landmarks_;
};

}  // namespace gamecam::game
