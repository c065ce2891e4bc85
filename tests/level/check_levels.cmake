# Regenerates the levels into a temporary folder and compares them byte for byte with the
# committed assets/levels. Run by CTest (test levelgen.ReproducesTheCommittedLevels):
#   cmake -DLEVELGEN=<levelgen> -DCOMMITTED=<assets/levels> -DOUT=<tmp> -DBUILD=<build dir>
#         -P check_levels.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${LEVELGEN}" --out "${OUT}" RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "levelgen --out ${OUT} failed (${result})")
endif()

set(regenerate "cmake --build ${BUILD} --target levels   (runs: levelgen --out ${COMMITTED})")
file(GLOB generated RELATIVE "${OUT}" "${OUT}/*.obj" "${OUT}/*.mtl")
file(GLOB committed RELATIVE "${COMMITTED}" "${COMMITTED}/*.obj" "${COMMITTED}/*.mtl")
set(problems "")
foreach(name IN LISTS generated)
  if(NOT EXISTS "${COMMITTED}/${name}")
    string(APPEND problems "  ${name}: generated but not committed\n")
  else()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/${name}" "${COMMITTED}/${name}"
                    RESULT_VARIABLE different)
    if(different)
      string(APPEND problems "  ${name}: differs from the generator's output\n")
    endif()
  endif()
endforeach()
foreach(name IN LISTS committed)
  if(NOT EXISTS "${OUT}/${name}")
    string(APPEND problems "  ${name}: committed but no longer generated (delete it)\n")
  endif()
endforeach()
list(LENGTH generated count)
if(count EQUAL 0)
  string(APPEND problems "  levelgen wrote no .obj/.mtl files\n")
endif()
if(problems)
  message(FATAL_ERROR "assets/levels is out of date with assets/levelgen:\n${problems}"
          "Regenerate and commit the levels:\n  ${regenerate}\n"
          "then: git add assets/levels && git commit")
endif()
message(STATUS "assets/levels matches levelgen (${count} files)")
