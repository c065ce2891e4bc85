# gamecam_compare: the golden-image comparator (tolerance, diff image, failure artefacts, the
# HTML report) and the `compare` command; gamecam-compare is that command on its own.
find_package(CLI11 REQUIRED)

add_library(gamecam_compare STATIC
  image_compare.cpp
  diff_image.cpp
  compare_report.cpp
  compare_cli.cpp)
target_link_libraries(gamecam_compare PUBLIC gamecam_scene gamecam_output PRIVATE CLI11::CLI11)
gamecam_warnings(gamecam_compare)

add_executable(gamecam-compare gamecam_compare_main.cpp)
target_link_libraries(gamecam-compare PRIVATE gamecam_compare)
gamecam_warnings(gamecam-compare)
