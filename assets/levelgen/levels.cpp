// The gamecam levels. Conventions for every level (see assets/README.md):
//   - metres, +Y up; the walkable ground is the top of a checkerboard slab at y = 0 (2 m tiles);
//   - the player spawns facing +X (yaw 0), so the third-person camera (TPC, 8 m at 30 deg:
//     about 6.9 m behind along -X and 4 m above the player's focus point, 1.2 m up: y ~ 5.2)
//     starts on the -X side; +Z is the player's right;
//   - the isometric camera sits ~60 m away along +(1, 1, 1) from the player (it looks along
//     (-1, -1, -1)).
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <gamecam/levelgen/levels.h>
#include <gamecam/levelgen/palette.h>

namespace gamecam::game {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// Assumed camera geometry the levels are laid out for (the defaults of GameCamera, TPC 30 deg
// at 8 m, and of PlayerSettings::focusHeight, 1.2 m).
constexpr double kFocusHeight = 1.2;                  // player focus above the feet
constexpr double kCameraHeight = kFocusHeight + 4.0;  // TPC at 30 deg, 8 m
constexpr double kCameraBehind = 6.93;                // 8 m * cos(30 deg)
constexpr double kTile = 2.0;                         // floor checker tile, m
constexpr int kPillarSegments = 16;

void Ground(LevelBuilder& b, Palette& m, double half, double thickness) {
  b.object("ground");
  // Separate statements: the order materials are declared in is the order of the MTL file,
  // and argument evaluation order differs between compilers.
  const int light = m("ground_light");
  const int dark = m("ground_dark");
  b.checkerSlab(Vec3(-half, -thickness, -half), Vec3(half, 0, half), kTile, light, dark);
}

/// Four small dark posts at the corners of a square, far from the action: fixed references
/// that make camera motion readable in an open level.
void Markers(LevelBuilder& b, Palette& m, double at) {
  b.object("markers");
  for (double x : {-at, at}) {
    for (double z : {-at, at})
      b.box(Vec3(x - 0.5, 0, z - 0.5), Vec3(x + 0.5, 1.0, z + 0.5), m("marker"));
  }
}

// ---------------------------------------------------------------------------------------------
// tour: a 60 x 60 m courtyard with every feature, visited by scripts/tour.yaml along lanes
// walked with the player always facing +X (forward, backward, strafe), so the route does not
// depend on the player's turn rate. Low 1 m "stopper" walls end each strafe at a known lane.

LevelBuilder Tour(double cell) {
  LevelBuilder b("tour",
                 "a 60 x 60 m courtyard: colonnade, tunnel, acute corner, low and high walls, "
                 "narrow L corridor, canopy overhang, stairs, bridge, 3 m ledge, ramp");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 31, 5);

  b.object("perimeter");  // 4 m high, 1 m thick; inner faces at x, z = +-30
  const int perimeter = m("perimeter");
  b.box(Vec3(-31, 0, -31), Vec3(-30, 4, 31), perimeter);
  b.box(Vec3(30, 0, -31), Vec3(31, 4, 31), perimeter);
  b.box(Vec3(-30, 0, -31), Vec3(30, 4, -30), perimeter);
  b.box(Vec3(-30, 0, 30), Vec3(30, 4, 31), perimeter);

  // Lane 1, z = -22, walked +X.
  b.object("colonnade");
  for (double x : {-20.0, -16.0, -12.0, -8.0}) {
    for (double z : {-25.0, -19.0}) b.pillar(x, z, 0, 5, 0.4, kPillarSegments, m("pillar"));
  }
  b.object("tunnel");  // inner x [0, 10], z [-24.5, -19.5], clear height 3 m
  const int tunnel = m("tunnel");
  b.box(Vec3(0, 0, -25.5), Vec3(10, 3, -24.5), tunnel);
  b.box(Vec3(0, 0, -19.5), Vec3(10, 3, -18.5), tunnel);
  b.box(Vec3(0, 3, -25.5), Vec3(10, 4, -18.5), tunnel);
  b.object("acute_corner");  // two 7 m walls meeting at 60 deg, apex (28, -22), open to -X
  const double arm = 6.0, half = 30.0 * M_PI / 180.0;
  const Vec2 apex(28, -22);
  b.wall(apex, apex + arm * Vec2(-std::cos(half), std::sin(half)), 0.5, 0, 7, m("corner"));
  b.wall(apex, apex + arm * Vec2(-std::cos(half), -std::sin(half)), 0.5, 0, 7, m("corner"));

  b.object("low_walls");
  const int low = m("wall_low");
  b.box(Vec3(19, 0, -9.65), Vec3(26, 1, -9.15), low);      // stops the strafe at z = -10
  b.box(Vec3(13.75, 0, -16), Vec3(14.25, 1, -11.5), low);  // lane 2 gate, gap z [-11.5, -8.5]
  b.box(Vec3(13.75, 0, -8.5), Vec3(14.25, 1, -4), low);
  b.box(Vec3(-9, 0, 4.35), Vec3(-3, 1, 4.85), low);      // stops the strafe at z = 4
  b.box(Vec3(6, 0, 13.35), Vec3(14, 1, 13.85), low);     // stops the strafe at z = 13
  b.box(Vec3(-30, 0, 24.35), Vec3(-24, 1, 24.85), low);  // stops the strafe at z = 24

  b.object("high_wall");  // lane 2, z = -10, walked backwards (-X) up to it
  b.box(Vec3(-7, 0, -15), Vec3(-6, 4, -5), m("wall_high"));

  b.object("corridor");  // lane 3: L corridor 2 m wide, 7 m walls; A along +X, B along +Z
  const int corridor = m("corridor");
  b.box(Vec3(0, 0, 2.5), Vec3(11, 7, 3.0), corridor);    // A south wall
  b.box(Vec3(0, 0, 5.0), Vec3(8.5, 7, 5.5), corridor);   // A north wall
  b.box(Vec3(10.5, 0, 3.0), Vec3(11, 7, 12), corridor);  // end wall / B east wall
  b.box(Vec3(8.0, 0, 5.5), Vec3(8.5, 7, 12), corridor);  // B west wall

  b.object("canopy");  // lane z = 13 walked backwards passes under it, clearance 3 m
  b.box(Vec3(-6, 3, 9), Vec3(2, 3.6, 17), m("canopy"));
  for (double x : {-5.5, 1.5}) {
    for (double z : {9.5, 16.5}) b.pillar(x, z, 0, 3, 0.3, kPillarSegments, m("pillar"));
  }

  // Lane 4, z = 24, walked +X: stairs, west platform, bridge, east terrace, ledge.
  b.object("stairs");
  b.stairs(Vec3(-22, 0, 24), Vec2(1, 0), 4.0, 15, 0.2, 0.4, m("stairs"));
  b.object("platforms");
  b.box(Vec3(-16, 0, 18), Vec3(-8, 3, 30), m("platform"));  // west platform
  b.box(Vec3(8, 0, 18), Vec3(18, 3, 30), m("platform"));    // east terrace; ledge at x = 18
  b.object("bridge");  // deck 3 m wide, 2.5 m clear underneath; 1 m parapets
  b.box(Vec3(-8, 2.5, 22.5), Vec3(8, 3, 25.5), m("bridge"));
  b.box(Vec3(-8, 3, 22.5), Vec3(8, 4, 22.75), m("parapet"));
  b.box(Vec3(-8, 3, 25.25), Vec3(8, 4, 25.5), m("parapet"));
  b.object("ramp");  // from the east yard up to the terrace, rising -X
  b.ramp(Vec3(26, 0, 20), Vec2(-1, 0), 4.0, 8.0, 3.0, m("ramp"));

  b.landmark("spawn", Vec3(-23, 0, -22), "lane 1 start, facing +X");
  b.landmark("colonnade", Vec3(-14, 0, -22), "pillars r 0.4 m, 5 m high, at x -20..-8, z -25/-19");
  b.landmark("tunnel", Vec3(5, 0, -22), "x 0..10, inner width 5 m, clear height 3 m, roof top 4 m");
  b.landmark("acute_corner", Vec3(26.8, 0, -22), "where the player stops in the 60 deg corner");
  b.landmark("lane2_start", Vec3(21, 0, -10), "after backing to x 21 and strafing to the stopper");
  b.landmark("low_gate", Vec3(14, 0, -10), "1 m wall with a 3 m gap z -11.5..-8.5");
  b.landmark("high_wall", Vec3(-5.65, 0, -10), "player backed against the 4 m wall (x -7..-6)");
  b.landmark("corridor_in", Vec3(0, 0, 4), "L corridor entrance, 2 m wide, 7 m walls");
  b.landmark("corridor_corner", Vec3(10.15, 0, 4), "player against the end wall; strafe +Z next");
  b.landmark("corridor_out", Vec3(10.15, 0, 13), "out of corridor B at the stopper");
  b.landmark("canopy", Vec3(-2, 0, 13), "under the canopy x -6..2, z 9..17, clearance 3 m");
  b.landmark("west_wall", Vec3(-29.65, 0, 13), "player backed against the west perimeter wall");
  b.landmark("stairs_foot", Vec3(-22, 0, 24), "15 steps of 0.2 m x 0.4 m up to 3 m");
  b.landmark("bridge", Vec3(0, 3, 24), "deck top 3 m, walkway z 22.75..25.25, underside 2.5 m");
  b.landmark("ledge", Vec3(18, 3, 24), "east edge of the terrace: 3 m drop to the east yard");
  b.landmark("east_yard", Vec3(21, 0, 24), "landing area; ramp back up at z 18..22");
  return b;
}

// ---------------------------------------------------------------------------------------------
// Situations (thesis fig. 4.1). Each on an 80 x 80 m floor, player spawning facing +X.

LevelBuilder ALedge(double cell) {
  LevelBuilder b("a_ledge",
                 "fig. 4.1 a: the player walks off a 6 m brink at x = 0; the camera behind "
                 "ends up occluded by the brink and inside the upper platform");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("upper_platform");
  b.box(Vec3(-40, 0, -15), Vec3(0, 6, 15), m("platform"));
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(-12, 6, 0), "on the upper platform, facing +X");
  b.landmark("brink", Vec3(0, 6, 0), "6 m drop");
  b.landmark("landing", Vec3(3, 0, 0),
             "within 8.3 m of the brink the brink blocks the TPC sight line; within 6.9 m the "
             "camera (5.2 m) is inside the 6 m platform");
  return b;
}

LevelBuilder BUnderObject(double cell) {
  LevelBuilder b("b_under_object",
                 "fig. 4.1 b: the player walks under a roof on four posts; the roof comes between "
                 "the camera above and behind and the player");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("roof");
  b.box(Vec3(0, 3, -8), Vec3(12, 3.5, 8), m("canopy"));
  for (double x : {0.5, 11.5}) {
    for (double z : {-7.5, 7.5}) b.pillar(x, z, 0, 3, 0.3, kPillarSegments, m("pillar"));
  }
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(-8, 0, 0), "facing +X");
  b.landmark("roof", Vec3(6, 0, 0), "under the roof x 0..12, z -8..8, underside 3 m, top 3.5 m");
  return b;
}

LevelBuilder CCorner(double cell) {
  LevelBuilder b("c_corner",
                 "fig. 4.1 c: the player walks under a thick block on stilts and out the far "
                 "side; the block's far lower corner (x 10, y 3) gets between camera and player");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("block");
  b.box(Vec3(0, 3, -6), Vec3(10, 9, 6), m("canopy"));
  for (double x : {0.6, 9.4}) {
    for (double z : {-5.4, 5.4}) b.pillar(x, z, 0, 3, 0.4, kPillarSegments, m("pillar"));
  }
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(-6, 0, 0), "facing +X");
  b.landmark("block", Vec3(5, 0, 0), "block x 0..10, z -6..6, y 3..9 (around the camera's 5.2 m)");
  b.landmark("corner", Vec3(10, 3, 0), "far lower edge the camera is forced through");
  b.landmark("exit", Vec3(18, 0, 0), "stop here: the desired camera (x ~11) is past the block");
  return b;
}

LevelBuilder DBackwardsObject(double cell) {
  LevelBuilder b("d_backwards_object",
                 "fig. 4.1 d: the player backs up towards a 3 m crate; the camera passes over it "
                 "and the crate blocks the sight line");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("crate");
  b.box(Vec3(-4, 0, -5), Vec3(0, 3, 5), m("crate"));
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(10, 0, 0), "facing +X, backs up along -X");
  b.landmark("crate", Vec3(0, 0, 0), "crate x -4..0, z -5..5, 3 m high (camera at ~5.2 m)");
  b.landmark("stop", Vec3(1, 0, 0), "within ~3.1 m of the crate the sight line is blocked");
  return b;
}

LevelBuilder EBackwardsWall(double cell) {
  LevelBuilder b("e_backwards_wall",
                 "fig. 4.1 e: the player backs up towards a 12 m high, 12 m thick block; the "
                 "camera behind is forced into it");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("big_wall");
  b.box(Vec3(-12, 0, -15), Vec3(0, 12, 15), m("wall_high"));
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(10, 0, 0), "facing +X, backs up along -X");
  b.landmark("wall_face", Vec3(0, 0, 0), "face at x = 0; the camera enters it when x < 6.9");
  b.landmark("stop", Vec3(0.35, 0, 0), "player against the wall, camera ~6.6 m inside it");
  return b;
}

LevelBuilder FAngleFloor(double cell) {
  LevelBuilder b("f_angle_floor",
                 "fig. 4.1 f: open floor on a 10 m thick slab; lowering the TPC angle below "
                 "about -9 deg drives the camera under the floor, into the slab");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 10);
  Markers(b, m, 15);
  b.landmark("spawn", Vec3(0, 0, 0), "facing +X");
  b.landmark("markers", Vec3(15, 0, 15), "1 m posts at (+-15, 0, +-15)");
  return b;
}

LevelBuilder GModeSwitch(double cell) {
  LevelBuilder b(
      "g_mode_switch",
      "fig. 4.1 g: the player stands under a 24 x 24 m, 2 m thick pavilion roof (underside 7 m); "
      "switching TPC -> isometric drives the camera up through the roof");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  b.object("pavilion");
  b.box(Vec3(-12, 7, -12), Vec3(12, 9, 12), m("canopy"));
  for (double x : {-11.0, 11.0}) {
    for (double z : {-11.0, 11.0}) b.pillar(x, z, 0, 7, 0.5, kPillarSegments, m("pillar"));
  }
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(0, 0, 0), "facing +X; TPC camera at ~(-6.9, 5.2, 0), under the roof");
  b.landmark("roof", Vec3(0, 7, 0),
             "roof x,z -12..12, y 7..9; the IC camera (~(35, 36, 35)) "
             "is above it and the roof hides the player");
  return b;
}

LevelBuilder HSameHeight(double cell) {
  LevelBuilder b("h_same_height",
                 "thesis 4.1 (same-height object): a lintel whose underside is 5 cm above the "
                 "camera's height; the camera passes under it, its sphere scraping it, while the "
                 "sight line to the player stays clear");
  b.setMaxCellSize(cell);
  Palette m(b);
  Ground(b, m, 40, 5);
  const double bottom = kCameraHeight + 0.05;  // 5.25 m
  b.object("gate");
  b.box(Vec3(-0.5, bottom, -8.8), Vec3(0.5, bottom + 0.8, 8.8), m("beam"));
  b.box(Vec3(-0.5, 0, -8.8), Vec3(0.5, bottom, -8.0), m("pillar"));
  b.box(Vec3(-0.5, 0, 8.0), Vec3(0.5, bottom, 8.8), m("pillar"));
  Markers(b, m, 30);
  b.landmark("spawn", Vec3(-4, 0, 0), "facing +X, walks +X under the gate");
  b.landmark("lintel", Vec3(0, bottom, 0), "x -0.5..0.5, z -8.8..8.8, y 5.25..6.05");
  b.landmark("camera_under", Vec3(kCameraBehind, 0, 0),
             "player here puts the camera (~5.2 m) right under the lintel");
  return b;
}

}  // namespace

std::vector<std::string> LevelNames() {
  return {"tour",
          "a_ledge",
          "b_under_object",
          "c_corner",
          "d_backwards_object",
          "e_backwards_wall",
          "f_angle_floor",
          "g_mode_switch",
          "h_same_height"};
}

LevelBuilder BuildLevel(const std::string& name, double maxCellSize) {
  static const std::map<std::string, LevelBuilder (*)(double)> kBuilders = {
      {"tour", Tour},
      {"a_ledge", ALedge},
      {"b_under_object", BUnderObject},
      {"c_corner", CCorner},
      {"d_backwards_object", DBackwardsObject},
      {"e_backwards_wall", EBackwardsWall},
      {"f_angle_floor", FAngleFloor},
      {"g_mode_switch", GModeSwitch},
      {"h_same_height", HSameHeight},
  };
  const auto it = kBuilders.find(name);
  if (it == kBuilders.end()) throw std::invalid_argument("no level named '" + name + "'");
  return it->second(std::max(0.0, maxCellSize));
}

LevelBuilder BuildDenseTour(std::size_t triangles) {
  // Triangles grow like 1 / cell^2 once the split faces dominate: a few secant steps on
  // log(count) against log(cell) land within a few per cent.
  const double target = static_cast<double>(triangles);
  double cell = 1.0;
  for (int i = 0; i < 6; ++i) {
    const double count = static_cast<double>(BuildLevel("tour", cell).triangleCount());
    if (std::abs(count - target) < 0.02 * target) break;
    cell *= std::sqrt(count / target);
  }
  return BuildLevel("tour", cell);
}

}  // namespace gamecam::game
