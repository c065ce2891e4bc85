# scripts/report (issue 6): runs it on two situations x two strategies into the build folder
# and checks its outputs (the Markdown table's rows and figures against the runs' own
# summary.json, the HTML page's plots), the random-play section (issue 13) on a small CI and
# validation set (its figures against the random_summary.json they came from), and that it
# exits 2 with a message when gamecam is missing, a strategy is unknown, the validation seeds
# are not a seed list or a run fails. Needs Debian's /usr/bin/python3 with
# python3-matplotlib (scripts/install-deps).
# The browser tests (label `browser`, check_pages.py) open the pages in headless Chromium: the
# golden report after a golden check failed on purpose, the two pages the report cases above
# write (fixture report_pages), and a broken page the checks must catch. They are skipped
# (exit 77) only where Chromium cannot start; screenshots stay in build/tests/report/browser/.
if(NOT TARGET gamecam)
  message(STATUS "tests/report: no gamecam target (the demo is not built): report tests skipped")
  return()
endif()
find_program(GAMECAM_REPORT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GAMECAM_REPORT_PYTHON)
  message(STATUS "tests/report: /usr/bin/python3 not found: report tests skipped")
  return()
endif()

set(check ${GAMECAM_REPORT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
    --report ${PROJECT_SOURCE_DIR}/scripts/report.py --gamecam $<TARGET_FILE:gamecam>
    --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR})
foreach(test WritesTheTableAndPlotsForTwoSituationsAndTwoStrategies WritesTheRandomPlaySection
             ExitsTwoWhenGamecamIsMissing ExitsTwoForAnUnknownStrategy ExitsTwoWhenARunFails
             ExitsTwoForBadValidationSeeds)
  add_test(NAME report.${test} COMMAND ${check} ${test})
  set_tests_properties(report.${test} PROPERTIES LABELS report TIMEOUT 300)
endforeach()
set_tests_properties(report.WritesTheTableAndPlotsForTwoSituationsAndTwoStrategies
                     report.WritesTheRandomPlaySection PROPERTIES FIXTURES_SETUP report_pages)

set(pages ${GAMECAM_REPORT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pages.py
    --gamecam $<TARGET_FILE:gamecam> --source ${PROJECT_SOURCE_DIR}
    --work ${CMAKE_CURRENT_BINARY_DIR}/browser --report-work ${CMAKE_CURRENT_BINARY_DIR})
foreach(test OpensTheGoldenReport OpensTheSituationsReports CatchesABrokenImageAndAScriptError)
  add_test(NAME browser.${test} COMMAND ${pages} ${test})
  set_tests_properties(browser.${test} PROPERTIES LABELS browser TIMEOUT 600
                                                  SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(browser.OpensTheSituationsReports PROPERTIES FIXTURES_REQUIRED report_pages)
