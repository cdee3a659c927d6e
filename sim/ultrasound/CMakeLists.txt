# The B-mode synthesizer: sources of bifurc::sim.
target_sources(bifurc_sim PRIVATE
  acoustic_scene.cc
  analytic_scene.cc
  bmode_simulator.cc
  doppler.cc
  flow_model.cc
  needle_scene.cc
  probe_pose.cc
  realism.cc
  ultrasound_config.cc
)
# The inner loops (hashing, convolutions) are written to auto-vectorise; -O2 does not try. They
# are compiled for several instruction sets (bmode_simulator.cc, BIFURC_SIMD_CLONES), and the
# images must not depend on which one runs: no contraction of a*b+c into FMA (GCC contracts in
# C++ by default wherever the target has FMA). -fno-math-errno lets the texture loops' sqrt be
# the (correctly rounded, the same) instruction in vector form; nothing here reads errno.
set_source_files_properties(bmode_simulator.cc TARGET_DIRECTORY bifurc_sim PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off;-fno-math-errno")
target_link_libraries(bifurc_sim PUBLIC opencv_core Eigen3::Eigen PRIVATE opencv_imgproc)
bifurc_fuzz_coverage(TARGET bifurc_sim ultrasound_config.cc)

# The phantom adapter is a separate target so that bifurc::sim does not depend on the CGAL
# phantoms library; the CLI links it.
add_library(bifurc_ultrasound_phantom phantom_flow.cc phantom_scene.cc realistic_scene.cc)
add_library(bifurc::ultrasound_phantom ALIAS bifurc_ultrasound_phantom)
target_link_libraries(bifurc_ultrasound_phantom PUBLIC bifurc::sim bifurc::phantoms)
# phantom_flow.cc's segment loop is compiled the same way (target_clones, bit-identical flow).
set_source_files_properties(phantom_flow.cc TARGET_DIRECTORY bifurc_ultrasound_phantom PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off")
# And doppler.cc's per-row draws (integers only; -ffp-contract=off keeps its doubles as at -O2).
set_source_files_properties(doppler.cc TARGET_DIRECTORY bifurc_sim PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off")
