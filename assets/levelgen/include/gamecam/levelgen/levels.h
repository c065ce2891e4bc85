// The gamecam levels: the tour courtyard and one level per thesis situation (fig. 4.1 a-g and
// the same-height object), built from closed primitives; see assets/README.md for each
// level's layout and coordinates.
#pragma once

#include <string>
#include <vector>

#include <gamecam/levelgen/level_builder.h>

namespace gamecam::game {

/// Names of every committed level, in the order levelgen writes them: "tour", "a_ledge",
/// "b_under_object", "c_corner", "d_backwards_object", "e_backwards_wall", "f_angle_floor",
/// "g_mode_switch", "h_same_height".
std::vector<std::string> LevelNames();

/// Builds the level `name` (one of LevelNames()); throws std::invalid_argument otherwise.
/// `maxCellSize` > 0 splits every face into cells no longer than that (metres), for dense
/// benchmark variants; the committed files use 0.
LevelBuilder BuildLevel(const std::string& name, double maxCellSize = 0);

/// The tour with faces split so it has about `triangles` triangles (within ~10 %): a dense
/// level for benchmarks, laid out exactly like the tour.
LevelBuilder BuildDenseTour(std::size_t triangles);

}  // namespace gamecam::game
