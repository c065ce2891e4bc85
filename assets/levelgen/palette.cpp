// The colours of the levels' materials.
#include <map>
#include <stdexcept>

#include <gamecam/levelgen/palette.h>

namespace gamecam::game {

int Palette::operator()(const std::string& name) {
  static const std::map<std::string, Eigen::Vector3d> kColours = {
      {"ground_light", {0.78, 0.76, 0.70}},  // sand
      {"ground_dark", {0.52, 0.50, 0.46}},   // dark sand
      {"perimeter", {0.50, 0.46, 0.43}},     // grey stone, outer walls
      {"wall_high", {0.72, 0.24, 0.18}},     // brick red, tall walls
      {"wall_low", {0.96, 0.58, 0.12}},      // orange, 1 m walls
      {"pillar", {0.93, 0.93, 0.89}},        // marble white
      {"tunnel", {0.22, 0.33, 0.62}},        // dark blue
      {"stairs", {0.96, 0.84, 0.22}},        // yellow
      {"platform", {0.33, 0.63, 0.33}},      // green
      {"bridge", {0.55, 0.37, 0.20}},        // wood brown
      {"parapet", {0.88, 0.46, 0.58}},       // pink, 1 m
      {"canopy", {0.56, 0.34, 0.72}},        // purple
      {"ramp", {0.18, 0.66, 0.66}},          // teal
      {"corridor", {0.46, 0.76, 0.93}},      // sky blue
      {"corner", {0.86, 0.22, 0.62}},        // magenta
      {"crate", {0.66, 0.47, 0.27}},         // light wood
      {"beam", {0.90, 0.74, 0.16}},          // gold
      {"marker", {0.20, 0.20, 0.22}},        // near black
      {"room", {0.85, 0.68, 0.52}},          // plaster beige, room walls
      {"ceiling", {0.60, 0.62, 0.80}},       // lavender grey, room ceilings
      {"overhang", {0.58, 0.60, 0.18}},      // olive, jutting roofs
  };
  const auto it = kColours.find(name);
  if (it == kColours.end()) throw std::logic_error("levels: no colour for material " + name);
  return builder_.material(name, it->second);
}

}  // namespace gamecam::game
