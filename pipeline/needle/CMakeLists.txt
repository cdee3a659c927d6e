# bifurc::needle — the needle plan a robot makes from BIFURC's insertion site (needle_plan.h) and
# its configuration (needle_config.h; docs/needle.md): which bifurcation, the probe over the site,
# the artery measured in the site images' segmentation, the needle's line and advance, all in the
# frame the robot believes. Uses bifurc::core and bifurc::method (BIFURC's bifurcations); no
# truth: the same plan serves a real robot. Its outcome is scored in pipeline/scoring.
add_library(bifurc_needle
  needle_plan.cc
)
add_library(bifurc::needle ALIAS bifurc_needle)
target_include_directories(bifurc_needle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_needle PUBLIC bifurc::core bifurc::method PRIVATE opencv_imgproc)
