# gamecam_output: PNG screenshots (stb_image_write + zlib), MP4 through an ffmpeg child
# process (frames converted to I420 here), PNG sequences, the progress line. No GL.
find_package(ZLIB REQUIRED)
find_path(GAMECAM_STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED
          DOC "folder holding stb/ (Debian: libstb-dev)")

add_library(gamecam_output STATIC
  atomic_file.cpp
  interrupt.cpp
  png_io.cpp
  png_encode_zlib.cpp
  png_encode_stb_deflate.cpp
  video_writer.cpp
  yuv420.cpp
  frame_sequence.cpp
  progress_line.cpp)
target_link_libraries(gamecam_output PUBLIC gamecam_scene PRIVATE ZLIB::ZLIB)
target_include_directories(gamecam_output SYSTEM PRIVATE ${GAMECAM_STB_INCLUDE_DIR})
# The I420 converter's loops vectorise at -O3 (bench_output's BM_Yuv420Convert720p).
set_source_files_properties(yuv420.cpp PROPERTIES COMPILE_OPTIONS "-O3")
gamecam_warnings(gamecam_output)
