# tools/ — everything a user runs, one room per role:
#   runner/   bifurc::scenario, bifurc::runner  the scenario file, and one scenario run as calls
#             over values: anatomy -> poses -> frames -> segmentation -> BIFURC -> score, with
#             the stage cache, scan files, anatomy truth and detection on recorded sweeps
#   studies/  bifurc::studies   many runs: suites, parameter sweeps (spec, run, merge), datasets
#   report/   bifurc::report    what a run, suite or sweep writes for people: run report,
#             figures, sequence formats, report.html
#   cli/      bifurc::cli       the `bifurc` command line (one file per command) and the
#             executables bifurc, bifurc-full, bifurc-render
#   python/   the Python module `bifurc` (docs/python.md)
#   scripts/  fuzzing, Slurm, training, study and table scripts
# setup.sh, demo.sh and test.sh stay here: they are the two commands a newcomer types and
# their shared set-up. Rooms use the ones above them in this list, never the ones below.
add_subdirectory(runner)
add_subdirectory(studies)
add_subdirectory(report)
add_subdirectory(cli)
if(BIFURC_PYTHON)
  add_subdirectory(python)
endif()
