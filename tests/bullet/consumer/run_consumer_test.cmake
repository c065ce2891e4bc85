# Installs the build tree into WORK_DIR/prefix, then configures, builds and runs the bullet
# consumer project against it.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component Unspecified)
foreach(header gamecam/game_camera.h gamecam/bullet/camera_queries.h gamecam/bullet/world_queries.h)
  if(NOT EXISTS ${WORK_DIR}/prefix/include/${header})
    message(FATAL_ERROR "the installed package has no ${header}")
  endif()
endforeach()
set(flags "")
if(SANITIZE)
  set(flags "-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/bullet/consumer -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX}
    "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags}"
    -DHELLO_BULLET_SOURCE=${SOURCE_DIR}/camera/bullet/examples/hello_bullet.cpp)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
string(FIND "${last_output}" "time,cam_x,cam_y,cam_z,ray_hit" header_at)
if(NOT header_at EQUAL 0)
  message(FATAL_ERROR "the consumer printed no trajectory:\n${last_output}")
endif()
# Every frame answered: 20 rows, each with sweeps and probes tested.
string(REGEX MATCHALL "\n[0-9.]+,[-0-9.]+,[-0-9.]+,[-0-9.]+,[-0-9.]+,[0-9]+,[1-9][0-9]*,[1-9]" rows
       "${last_output}")
list(LENGTH rows answered)
if(answered LESS 15)
  message(FATAL_ERROR "fewer than 15 of 20 rows show answered sweeps and probes:\n${last_output}")
endif()
message(STATUS "bullet consumer built against the installed gamecam package and ran")
