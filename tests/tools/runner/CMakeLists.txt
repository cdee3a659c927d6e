# tests for tools/runner/: the scenario file, its key bounds and the runner
bifurc_add_test(scenario_test scenario_test.cc bifurc::scenario)
# every numeric key of the registry just past / just inside each bound
bifurc_add_test(key_bounds_test key_bounds_test.cc bifurc::scenario)
bifurc_add_test(runner_test runner_test.cc bifurc::runner)
# the on-disk anatomy cache (tools/runner/anatomy_cache.h), as a library and through bifurc
bifurc_add_test(anatomy_cache_test anatomy_cache_test.cc bifurc::runner)
bifurc_add_test(stage_keys_test stage_keys_test.cc bifurc::runner)
# every shipped scenario images its insertion range and the needle's path on 50 anatomies
bifurc_add_test(scenario_coverage_test scenario_coverage_test.cc bifurc::runner)
