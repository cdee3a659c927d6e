# tests for tools/, one folder per room: runner/, studies/, report/, cli/ (the bifurc CLI as a
# user runs it), python/ (the module under pytest) and scripts/ (the house rules).
bifurc_test_executable(tools_tests)
# The CLI tests run build/bin/bifurc.
add_dependencies(tools_tests bifurc)
add_subdirectory(runner)
add_subdirectory(studies)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(python)
add_subdirectory(scripts)
