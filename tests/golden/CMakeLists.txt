# Golden-image tests: one CTest test per playthrough script (scripts/**/*.yaml).
# Each compares the script's screenshots with tests/golden/<name>/*.png and its
# simulation state hash with tests/golden/<name>/golden.json. Goldens change only
# through `cmake --build build --target update-goldens` (or gamecam golden update).
file(GLOB_RECURSE GAMECAM_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.yaml)
set(report ${CMAKE_BINARY_DIR}/golden-report)
foreach(script ${GAMECAM_SCRIPTS})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scripts ${script})
  string(REGEX REPLACE "\\.yaml$" "" name ${rel})
  add_test(NAME golden/${name}
           COMMAND gamecam golden check ${script} --report ${report} --quiet)
  set_tests_properties(golden/${name} PROPERTIES LABELS golden TIMEOUT 600)
endforeach()
# A clean report folder per run: the first golden test clears it (fixture).
add_test(NAME golden.clear-report COMMAND ${CMAKE_COMMAND} -E rm -rf ${report})
set_tests_properties(golden.clear-report PROPERTIES FIXTURES_SETUP golden_report)
foreach(script ${GAMECAM_SCRIPTS})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scripts ${script})
  string(REGEX REPLACE "\\.yaml$" "" name ${rel})
  set_tests_properties(golden/${name} PROPERTIES FIXTURES_REQUIRED golden_report)
endforeach()

# ...and the last one rebuilds report.html from every failure file of the run.
add_test(NAME golden.report COMMAND gamecam golden report --report ${report})
set_tests_properties(golden.report PROPERTIES FIXTURES_CLEANUP golden_report)

add_custom_target(update-goldens
  COMMAND gamecam golden update ${GAMECAM_SCRIPTS}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Re-rendering every script's goldens into tests/golden (look at them before committing)"
  USES_TERMINAL)
