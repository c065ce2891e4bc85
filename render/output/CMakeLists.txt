# gamecam_output: PNG screenshots (libspng over zlib), MP4 through an ffmpeg child
# process (frames converted to I420 here), PNG sequences, the progress line, JSON files
# (nlohmann-json). No GL.
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET GLOBAL spng)  # Debian: libspng-dev

add_library(gamecam_output STATIC
  atomic_file.cpp
  json_file.cpp
  interrupt.cpp
  png_io.cpp
  png_chunk_check.cpp
  video_writer.cpp
  yuv420.cpp
  frame_sequence.cpp
  progress_line.cpp)
target_link_libraries(gamecam_output PUBLIC gamecam_scene nlohmann_json::nlohmann_json
                                      PRIVATE PkgConfig::SPNG ZLIB::ZLIB)
# The I420 converter's loops vectorise at -O3 (bench_output's BM_Yuv420Convert720p).
set_source_files_properties(yuv420.cpp PROPERTIES COMPILE_OPTIONS "-O3")
gamecam_warnings(gamecam_output)
