# Installs the build tree into WORK_DIR/prefix, then configures, builds and
# runs the consumer project against it. Fails on any step's error.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component Unspecified)
if(NOT EXISTS ${WORK_DIR}/prefix/include/gamecam/game_camera.h)
  message(FATAL_ERROR "the installed package has no gamecam/game_camera.h")
endif()
set(flags "")
if(SANITIZE)
  set(flags "-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/camera/consumer -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX}
    "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags}"
    -DHELLO_CAMERA_SOURCE=${SOURCE_DIR}/camera/examples/hello_camera.cpp)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
string(FIND "${last_output}" "time,mode,player_x" header_at)
if(NOT header_at EQUAL 0)
  message(FATAL_ERROR "the consumer printed no trajectory:\n${last_output}")
endif()
message(STATUS "consumer built against the installed gamecam package and ran")
