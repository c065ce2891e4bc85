# Golden-image tests: one CTest test per playthrough script (scripts/**/*.yaml), plus one
# per situation script and extra strategy (GAMECAM_GOLDEN_SITUATION_STRATEGIES). Each
# compares the script's screenshots with tests/golden/<name>/*.png (<name>@<strategy> for
# the extra strategies) and its simulation state hash with the golden.json there. Goldens
# change only through `cmake --build build --target update-goldens` (or gamecam golden
# update).
file(GLOB_RECURSE GAMECAM_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.yaml)
file(GLOB GAMECAM_SITUATION_SCRIPTS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/scripts/situations/*.yaml)
# The situation scripts play under `none` (their own setting); each is also a golden set
# under these strategies, so each thesis situation is pinned at its key moments under the
# thesis's best setting and under smart, the default.
set(GAMECAM_GOLDEN_SITUATION_STRATEGIES ray smart)
# Scripts (names as below: the path under scripts/ without .yaml) whose goldens are not made
# yet: they get no golden test until their goldens are committed and the name leaves this list.
set(GAMECAM_GOLDEN_PENDING)

set(report ${CMAKE_BINARY_DIR}/golden-report)
set(golden_tests)
foreach(script ${GAMECAM_SCRIPTS})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scripts ${script})
  string(REGEX REPLACE "\\.yaml$" "" name ${rel})
  if(name IN_LIST GAMECAM_GOLDEN_PENDING)
    continue()
  endif()
  add_test(NAME golden/${name}
           COMMAND gamecam golden check ${script} --report ${report} --quiet)
  list(APPEND golden_tests golden/${name})
endforeach()
foreach(strategy ${GAMECAM_GOLDEN_SITUATION_STRATEGIES})
  foreach(script ${GAMECAM_SITUATION_SCRIPTS})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scripts ${script})
    string(REGEX REPLACE "\\.yaml$" "" name ${rel})
    add_test(NAME golden/${name}@${strategy}
             COMMAND gamecam golden check ${script} --avoidance ${strategy} --report ${report}
                     --quiet)
    list(APPEND golden_tests golden/${name}@${strategy})
  endforeach()
endforeach()
set_tests_properties(${golden_tests} PROPERTIES LABELS golden TIMEOUT 600
                                                FIXTURES_REQUIRED golden_report)
# The corpus of real levels (scripts/corpus/ and the FZK house) also carries the corpus label.
foreach(test ${golden_tests})
  if(test MATCHES "^golden/(corpus/|house$)")
    set_tests_properties(${test} PROPERTIES LABELS "golden;corpus")
  endif()
endforeach()

# A clean report folder per run: the first golden test clears it (fixture)...
add_test(NAME golden.clear-report COMMAND ${CMAKE_COMMAND} -E rm -rf ${report})
set_tests_properties(golden.clear-report PROPERTIES FIXTURES_SETUP golden_report)
# ...and the last one rebuilds report.html from every failure file of the run.
add_test(NAME golden.report COMMAND gamecam golden report --report ${report})
set_tests_properties(golden.report PROPERTIES FIXTURES_CLEANUP golden_report)

set(update_commands COMMAND gamecam golden update ${GAMECAM_SCRIPTS})
foreach(strategy ${GAMECAM_GOLDEN_SITUATION_STRATEGIES})
  list(APPEND update_commands COMMAND gamecam golden update ${GAMECAM_SITUATION_SCRIPTS}
       --avoidance ${strategy})
endforeach()
add_custom_target(update-goldens
  ${update_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Re-rendering every script's goldens into tests/golden (look at them before committing)"
  USES_TERMINAL)
