# tests for tools/scripts/: the house rules the scripts check.
add_test(NAME HouseRules.NoModulesIncludeEachOther COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/scripts/check_includes.py
  ${CMAKE_SOURCE_DIR})
# the study's table scripts (pytest, as the Python module's tests run)
add_test(NAME python_results_tables
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_results_tables.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
