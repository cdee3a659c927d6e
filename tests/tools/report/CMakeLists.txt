# tests for tools/report/ (report.html): the C++ parts with GoogleTest, and the pages
# themselves in headless Chromium through the DevTools protocol (report_pages_test.mjs, Node's
# standard library only; chromium and node from Debian, tools/setup.sh). The browser tests are
# not repeated under the sanitizers: they test the pages, which the sanitized build writes with
# the same code that report_test.cc runs there.
bifurc_add_test(report_test report_test.cc bifurc::report opencv_imgcodecs opencv_imgproc)
if(NOT BIFURC_SANITIZE)
  find_program(BIFURC_NODE node)
  foreach(case run suite sweep)
    add_test(NAME ReportPages.${case}
      COMMAND ${BIFURC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_pages_test.mjs ${case} --bifurc $<TARGET_FILE:bifurc>
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(ReportPages.${case} PROPERTIES TIMEOUT 300 ENVIRONMENT "${BIFURC_TEST_CACHE_ENVIRONMENT}")
  endforeach()
  # Seconds measured on the loaded 2-core machine: the slowest start first (tests/test_costs.cmake).
  set_tests_properties(ReportPages.run PROPERTIES COST 30)
  set_tests_properties(ReportPages.suite PROPERTIES COST 24)
  set_tests_properties(ReportPages.sweep PROPERTIES COST 20)
endif()
