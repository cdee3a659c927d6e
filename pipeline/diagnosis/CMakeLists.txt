# bifurc::diagnosis — why a run failed, from the exact labels (docs/diagnosis.md): the true
# vessels of every mask region, erosion piece, detection, track and bifurcation
# (attribution.h), the stage that lost a missed target, the cause of every false positive and
# the smallest threshold change that removes it (diagnosis.h). Uses bifurc::core,
# bifurc::method and bifurc::scoring (the causes' words, causes.h); like everything under
# pipeline/, no simulator: a recorded sweep with exact label masks is diagnosed the same way.
add_library(bifurc_diagnosis
  attribution.cc
  diagnosis_run.cc  # Diagnose (diagnosis.h) with the internal pieces (diagnosis_internal.h)
  diagnosis_trail.cc
  diagnosis_fp.cc
  diagnosis_json.cc
)
add_library(bifurc::diagnosis ALIAS bifurc_diagnosis)
target_include_directories(bifurc_diagnosis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_diagnosis PUBLIC bifurc::core bifurc::method bifurc::scoring PRIVATE opencv_imgproc)
