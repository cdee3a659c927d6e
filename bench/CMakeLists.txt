# Benchmarks (Google Benchmark), run by hand; numbers go into the docs, never into tests.
#   bench/startup.sh                  whole-process timings of short bifurc commands (plain script)
#   build/bin/bifurc_bench_pipeline   stages after segmentation, 120-frame 256x256 sweeps
add_executable(bifurc_bench_pipeline pipeline_bench.cc)
target_link_libraries(bifurc_bench_pipeline PRIVATE bifurc::pipeline bifurc::sim benchmark::benchmark)
#   build/bin/bifurc_bench_ultrasound B-mode synthesizer, 256 x 512, fps and per-stage cost
add_executable(bifurc_bench_ultrasound ultrasound_bench.cc)
target_link_libraries(bifurc_bench_ultrasound PRIVATE bifurc::ultrasound_phantom benchmark::benchmark)

# The simulated robotic scan: 4 s sweep vs real time, OSMesa render rate.
add_executable(bifurc_bench_sim sim_bench.cc)
target_link_libraries(bifurc_bench_sim PRIVATE bifurc::sim bifurc::sim_render benchmark::benchmark)

#   build/bin/bifurc_bench_phantoms   default phantom build (whole scene, scan extent), ground truth, 256x256 label mask
add_executable(bifurc_bench_phantoms phantoms_bench.cc)
target_link_libraries(bifurc_bench_phantoms PRIVATE bifurc::phantoms bifurc::scenario benchmark::benchmark)

#   build/bin/bifurc_bench_calibration  wire-phantom calibration: whole simulated run, the solve alone
add_executable(bifurc_bench_calibration calibration_bench.cc)
target_link_libraries(bifurc_bench_calibration PRIVATE bifurc::sim benchmark::benchmark)

#   build/bin/bifurc_bench_learned    learned backend: one 256x256 frame through the ONNX model, model load
add_executable(bifurc_bench_learned learned_bench.cc)
target_link_libraries(bifurc_bench_learned PRIVATE bifurc::pipeline benchmark::benchmark)
