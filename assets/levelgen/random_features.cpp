// Random level features. Every draw is its own statement: the order of the random numbers is
// the order of the statements, not of a compiler's argument evaluation.
#include "random_features.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace gamecam::game {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

constexpr double kPlayerRadius = 0.35;  // m, PlayerSettings::radius
constexpr double kOutside = 1.0;        // m, feet of spawn points outside a feature to its side
constexpr double kRoofThickness = 0.3;  // m, corridor roofs and room ceilings

/// "2.60": metres with two decimals, from integer centimetres (no locale, no printf).
std::string M(double metres) {
  const long long cm = std::llround(metres * 100.0);
  const long long a = cm < 0 ? -cm : cm;
  const std::string frac = std::to_string(a % 100);
  return (cm < 0 ? "-" : "") + std::to_string(a / 100) + "." + (frac.size() < 2 ? "0" : "") + frac;
}

/// A random heading, a whole multiple of 15 deg.
double RandomYaw(FeatureSite& s) { return 15.0 * static_cast<double>(s.random().range(0, 23)); }

/// The yaw of an axis-aligned direction: +X 0, +Z 90, -X 180, -Z 270.
double AxisYaw(const Vec2& d) {
  if (std::abs(d.x()) >= std::abs(d.y())) return d.x() > 0 ? 0.0 : 180.0;
  return d.y() > 0 ? 90.0 : 270.0;
}

// ---- room ----------------------------------------------------------------------------------

/// One side wall of a room, running along x (alongX) or z.
struct Side {
  bool alongX;
  double c0, c1;  // the wall's extent across its length
  double a0, a1;  // its extent along its length
};

void SideBox(FeatureSite& s, const Side& side, double a0, double a1, double y0, double y1) {
  if (a1 - a0 < 0.01 || y1 - y0 < 0.01) return;
  if (side.alongX) {
    s.box(Vec3(a0, y0, side.c0), Vec3(a1, y1, side.c1), "room");
  } else {
    s.box(Vec3(side.c0, y0, a0), Vec3(side.c1, y1, a1), "room");
  }
}

/// The side's wall up to `height`, with a door gap `door` wide centred at `doorAt` along it
/// (door <= 0: none) and a lintel above the gap when the wall is 0.3 m taller than the door.
void DoorWall(FeatureSite& s, const Side& side, double height, double doorAt, double door,
              double doorHeight) {
  if (door <= 0) {
    SideBox(s, side, side.a0, side.a1, 0, height);
    return;
  }
  SideBox(s, side, side.a0, doorAt - door / 2, 0, height);
  SideBox(s, side, doorAt + door / 2, side.a1, 0, height);
  if (height - doorHeight >= 0.3)
    SideBox(s, side, doorAt - door / 2, doorAt + door / 2, doorHeight, height);
}

void Room(FeatureSite& s) {
  const double h = s.half();
  const double width = s.cm(5.0, std::min(12.0, 2 * h));
  const double depth = s.cm(5.0, std::min(12.0, 2 * h));
  const double t = s.cm(0.2, 0.4);
  const bool ceiling = s.random().percent(50);
  const double height = ceiling ? s.cm(2.3, 3.2) : s.cm(2.5, 5.0);
  const double doorHeightDrawn = s.cm(2.1, 2.6);
  const double doorHeight = std::min(height, doorHeightDrawn);
  const double x = width / 2, z = depth / 2;
  // South, north (along x, full width), west, east (along z, between them).
  const Side sides[4] = {{true, -z, -z + t, -x, x},
                         {true, z - t, z, -x, x},
                         {false, -x, -x + t, -z + t, z - t},
                         {false, x - t, x, -z + t, z - t}};
  bool door[4];
  int doors = 0;
  for (bool& d : door) {
    d = s.random().percent(60);
    doors += d ? 1 : 0;
  }
  if (doors == 0) door[s.random().range(0, 3)] = true;
  int firstDoor = -1;
  double firstAt = 0;
  for (int i = 0; i < 4; ++i) {
    const Side& side = sides[i];
    double doorWidth = 0, at = 0;
    if (door[i]) {
      doorWidth = s.cm(1.2, 2.0);
      at = s.cm(side.a0 + 0.5 + doorWidth / 2, side.a1 - 0.5 - doorWidth / 2);
      if (firstDoor < 0) firstDoor = i, firstAt = at;
    }
    DoorWall(s, side, height, at, doorWidth, doorHeight);
  }
  if (ceiling) {
    s.box(Vec3(-x, height, -z), Vec3(x, height + kRoofThickness, z), "ceiling");
  }
  s.feature().variant = ceiling ? "ceiling" : "open";
  s.feature().summary = M(width) + " x " + M(depth) + " m, walls " + M(height) + " m" +
                        (ceiling ? " under a ceiling" : ", open top");
  const double yaw = RandomYaw(s);
  s.spawn(0, 0, 0, yaw,
          ceiling ? "inside, under a " + M(height) + " m ceiling"
                  : "inside, open top, " + M(height) + " m walls");
  // Outside the first door, facing in.
  const double out = kOutside;
  const Vec3 atDoor[4] = {
      {firstAt, 0, -z - out}, {firstAt, 0, z + out}, {-x - out, 0, firstAt}, {x + out, 0, firstAt}};
  const double inward[4] = {90, 270, 0, 180};
  const Vec3& p = atDoor[firstDoor];
  s.spawn(p.x(), 0, p.z(), inward[firstDoor], "outside a door, facing in");
}

// ---- corridor ------------------------------------------------------------------------------

/// The polyline `path` (axis-aligned, turning 90 deg at every inner vertex) offset by `d` to
/// its left (negative: right).
std::vector<Vec2> Offset(const std::vector<Vec2>& path, double d) {
  auto normal = [&](std::size_t i) {  // left normal of segment i
    const Vec2 dir = (path[i + 1] - path[i]).normalized();
    return Vec2(-dir.y(), dir.x());
  };
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    Vec2 n = Vec2::Zero();
    if (i > 0) n += normal(i - 1);
    if (i + 1 < path.size()) n += normal(i);
    out.push_back(path[i] + d * n);
  }
  return out;
}

/// Box around the axis-aligned segment a-b, grown by `pad` on every side, from y0 to y1.
void SegmentBox(FeatureSite& s, const Vec2& a, const Vec2& b, double pad, double y0, double y1,
                const std::string& material) {
  const Vec2 lo = a.cwiseMin(b) - Vec2(pad, pad), hi = a.cwiseMax(b) + Vec2(pad, pad);
  s.box(Vec3(lo.x(), y0, lo.y()), Vec3(hi.x(), y1, hi.y()), material);
}

void Corridor(FeatureSite& s) {
  const double w = s.cm(1.8, 3.0);
  const double t = s.cm(0.3, 0.5);
  const double height = s.cm(3.0, 8.0);
  const bool roofed = s.random().percent(40);
  const bool u = s.random().percent(50);
  const double e = w / 2 + t, g = s.half() - e;  // the centre line stays in [-g, g]
  std::vector<Vec2> path;
  if (u) {
    const double x1 = g - s.cm(0, 1.0);
    const double gap = s.cm(w + t, 2 * g);  // >= w + t: the legs' inner walls stay out of both
    const double x3 = -g + s.cm(0, 2.0);
    path = {{-g, -g}, {x1, -g}, {x1, -g + gap}, {x3, -g + gap}};
  } else {
    const double z0 = -g + s.cm(0, 1.5);
    const double x1 = g - s.cm(0, 1.5);
    path = {{-g, z0}, {x1, z0}, {x1, g}};
  }
  for (double side : {1.0, -1.0}) {
    const std::vector<Vec2> line = Offset(path, side * (w / 2 + t / 2));
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      SegmentBox(s, line[i], line[i + 1], t / 2, 0, height, "corridor");
    }
  }
  if (roofed) {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      SegmentBox(s, path[i], path[i + 1], e, height, height + kRoofThickness, "tunnel");
    }
  }
  s.feature().variant = std::string(u ? "U" : "L") + (roofed ? " roofed" : " open");
  s.feature().summary = std::string(u ? "U" : "L") + " turn, " + M(w) + " m wide, walls " +
                        M(height) + " m" + (roofed ? ", roofed" : "");
  const Vec2 d0 = (path[1] - path[0]).normalized(), d1 = (path[2] - path[1]).normalized();
  const Vec2 in = path[0] + 1.5 * d0;
  const std::string what = M(w) + " m " + (u ? "U" : "L") + " corridor";
  s.spawn(in.x(), 0, in.y(), AxisYaw(d0), "inside a " + what + ", facing along it");
  s.spawn(path[1].x(), 0, path[1].y(), AxisYaw(d1), "in the first turn of a " + what);
}

// ---- pillar field --------------------------------------------------------------------------

void PillarField(FeatureSite& s) {
  const double h = s.half();
  const double r = s.cm(0.3, 0.8);
  const double spacing = s.cm(std::max(2.0, 2 * r + 1.2), 5.0);  // gaps >= 1.2 m
  const long long reach = std::llround((2 * h - 2 * r) * 100), step = std::llround(spacing * 100);
  const int count = static_cast<int>(std::min(6LL, reach / step + 1));
  int built = 0;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      const double height = s.cm(2.0, 8.0);
      if (s.random().percent(10)) continue;  // a gap in the grid
      const double x = (i - (count - 1) / 2.0) * spacing, z = (j - (count - 1) / 2.0) * spacing;
      s.pillar(x, z, 0, height, r, "pillar");
      ++built;
    }
  }
  if (built == 0) s.pillar(-spacing / 2, -spacing / 2, 0, 4.0, r, "pillar");
  s.feature().variant = "grid";
  s.feature().summary = std::to_string(count) + " x " + std::to_string(count) + " pillars r " +
                        M(r) + " m, " + M(spacing) + " m apart, 2-8 m high";
  // Between four pillars: the middle of a grid square.
  const double at = count % 2 == 0 ? 0.0 : spacing / 2;
  s.spawn(at, 0, at, RandomYaw(s), "among pillars r " + M(r) + " m, " + M(spacing) + " m apart");
}

// ---- wall behind ---------------------------------------------------------------------------

void WallBehind(FeatureSite& s) {
  const double h = s.half();
  const double length = s.cm(5.0, 2 * h);
  const double thick = s.cm(0.5, 2.0);
  const double height = s.cm(5.0, 12.0);
  const bool corner = s.random().percent(40);
  const double back = s.cm(0.4, 1.5);  // from the wall to the player's back
  s.box(Vec3(-length / 2, 0, -h), Vec3(length / 2, height, -h + thick), "wall_high");
  double x = 0;
  if (corner) {
    const double depth = s.cm(3.0, 6.0);
    const double side = s.cm(0.4, 1.5);
    s.box(Vec3(length / 2 - thick, 0, -h + thick), Vec3(length / 2, height, -h + thick + depth),
          "wall_high");
    x = length / 2 - thick - side - kPlayerRadius;
  } else {
    x = s.cm(-length / 2 + 1.0, length / 2 - 1.0);
  }
  s.feature().variant = corner ? "corner" : "flat";
  s.feature().summary = M(length) + " m long, " + M(height) + " m high, " + M(thick) + " m thick" +
                        (corner ? ", with a side wall" : "");
  s.spawn(x, 0, -h + thick + back + kPlayerRadius, 90,
          "back " + M(back) + " m from a " + M(height) + " m wall" +
              (corner ? " in a corner" : "") + ", facing away");
}

// ---- ledge ---------------------------------------------------------------------------------

void Ledge(FeatureSite& s) {
  const double h = s.half();
  const double top = s.cm(1.5, 4.0);
  const bool ramp = s.random().percent(50);
  const double room = 2 * h - 3.0;  // the access leaves at least 3 m for the platform
  int steps = 0;
  double rise = 0, tread = 0, access = 0;
  if (ramp) {
    access = s.cm(top / 0.65, std::min(room, top / 0.35));  // 19-33 deg
  } else {
    steps = static_cast<int>((std::llround(top * 100) + 24) / 25);  // rises <= 0.25 m
    rise = top / steps;
    tread = s.cm(0.30, std::min(0.40, room / steps));
    access = steps * tread;
  }
  const double length = s.cm(3.0, std::min(8.0, 2 * h - access));
  const double depth = s.cm(3.0, std::min(8.0, 2 * h - 1.2));
  const double width = s.cm(1.5, depth);
  const double x0 = -h + s.cm(0, 2 * h - access - length);
  const bool backWall = s.random().percent(40);
  if (ramp) {
    s.ramp(Vec3(x0, 0, 0), Vec2(1, 0), width, access, top, "ramp");
  } else {
    s.stairs(Vec3(x0, 0, 0), Vec2(1, 0), width, steps, rise, tread, "stairs");
  }
  const double brink = x0 + access + length;
  s.box(Vec3(x0 + access, 0, -depth / 2), Vec3(brink, top, depth / 2), "platform");
  if (backWall) {
    const double wallTop = top + s.cm(1.5, 4.0);
    s.box(Vec3(x0, 0, -depth / 2 - 0.5), Vec3(brink, wallTop, -depth / 2), "wall_high");
  }
  const std::string by = ramp ? "ramp" : "stairs";
  s.feature().variant = by;
  s.feature().summary = M(length) + " x " + M(depth) + " m platform " + M(top) +
                        " m high, reached by " + by + (backWall ? ", a wall along one side" : "");
  s.spawn(brink - 1.0, top, 0, 0, "on a " + M(top) + " m ledge, facing the drop");
  s.spawn(x0 - 0.7, 0, 0, 0, "at the foot of the " + by + " up to a " + M(top) + " m ledge");
}

// ---- stairs --------------------------------------------------------------------------------

void Stairs(FeatureSite& s) {
  const double h = s.half();
  const int steps = static_cast<int>(s.random().range(4, 10));
  const double rise = s.cm(0.15, 0.25);
  const double landing = s.cm(1.5, 3.0);
  const double width = s.cm(1.5, 4.0);
  const double tread = s.cm(0.28, std::min(0.40, (2 * h - landing) / (2 * steps)));
  const double run = steps * tread, total = 2 * run + landing, top = steps * rise;
  const double x0 = -total / 2;
  s.stairs(Vec3(x0, 0, 0), Vec2(1, 0), width, steps, rise, tread, "stairs");
  s.box(Vec3(x0 + run, 0, -width / 2), Vec3(x0 + run + landing, top, width / 2), "platform");
  s.stairs(Vec3(x0 + total, 0, 0), Vec2(-1, 0), width, steps, rise, tread, "stairs");
  s.feature().variant = "up_down";
  s.feature().summary = std::to_string(steps) + " steps of " + M(rise) + " x " + M(tread) +
                        " m up to a " + M(top) + " m landing and down, " + M(width) + " m wide";
  s.spawn(x0 - 0.8, 0, 0, 0, "at the foot of " + std::to_string(steps) + " steps, facing up");
  s.spawn(x0 + run + landing / 2, top, 0, RandomYaw(s), "on a " + M(top) + " m stair landing");
}

// ---- stilts --------------------------------------------------------------------------------

void Stilts(FeatureSite& s) {
  const double h = s.half();
  const double sx = s.cm(4.0, std::min(10.0, 2 * h));
  const double sz = s.cm(4.0, std::min(10.0, 2 * h));
  const double clear = s.cm(2.2, 3.5);
  const double thick = s.cm(0.5, 3.0);
  const double r = s.cm(0.3, 0.6);
  s.box(Vec3(-sx / 2, clear, -sz / 2), Vec3(sx / 2, clear + thick, sz / 2), "canopy");
  for (double x : {-1.0, 1.0}) {
    for (double z : {-1.0, 1.0}) {
      s.pillar(x * (sx / 2 - r - 0.1), z * (sz / 2 - r - 0.1), 0, clear, r, "pillar");
    }
  }
  s.feature().variant = thick >= 1.5 ? "thick" : "thin";
  s.feature().summary =
      M(sx) + " x " + M(sz) + " x " + M(thick) + " m block, clear height " + M(clear) + " m";
  s.spawn(0, 0, 0, RandomYaw(s), "under a block on stilts, clear height " + M(clear) + " m");
  s.spawn(-sx / 2 - kOutside, 0, 0, 0, "beside a block on stilts, facing under it");
}

// ---- overhang ------------------------------------------------------------------------------

void Overhang(FeatureSite& s) {
  const double h = s.half();
  const double length = s.cm(5.0, 2 * h);
  const double thick = s.cm(0.5, 1.0);
  const double under = s.cm(2.5, 4.0);
  const double roof = s.cm(0.3, 0.8);
  const double jut = s.cm(2.0, std::min(5.0, 2 * h - thick - 1.5));
  const double above = s.cm(0.5, 4.0);
  const double roofLength = s.cm(3.0, length);
  const double face = -h + thick;
  s.box(Vec3(-length / 2, 0, -h), Vec3(length / 2, under + roof + above, face), "wall_high");
  s.box(Vec3(-roofLength / 2, under, face), Vec3(roofLength / 2, under + roof, face + jut),
        "overhang");
  s.feature().variant = jut >= 3.5 ? "deep" : "shallow";
  s.feature().summary = "roof " + M(under) + " m up, jutting " + M(jut) + " m, " + M(roofLength) +
                        " m wide, out of a " + M(under + roof + above) + " m wall";
  s.spawn(0, 0, face + 1.0, 90, "under a roof " + M(under) + " m up, facing out");
  s.spawn(0, 0, face + jut + 1.5, 270, "in front of an overhang, facing the wall");
}

}  // namespace

void BuildFeature(FeatureKind kind, FeatureSite& site) {
  switch (kind) {
    case FeatureKind::Room:
      return Room(site);
    case FeatureKind::Corridor:
      return Corridor(site);
    case FeatureKind::PillarField:
      return PillarField(site);
    case FeatureKind::WallBehind:
      return WallBehind(site);
    case FeatureKind::Ledge:
      return Ledge(site);
    case FeatureKind::Stairs:
      return Stairs(site);
    case FeatureKind::Stilts:
      return Stilts(site);
    case FeatureKind::Overhang:
      return Overhang(site);
  }
}

}  // namespace gamecam::game
