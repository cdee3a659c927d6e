# tests for tools/scripts/: the house rules the scripts check.
add_test(NAME HouseRules.NoModulesIncludeEachOther COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/scripts/check_includes.py
  ${CMAKE_SOURCE_DIR})
