#pragma once
/// @file
/// BIFURC_SIMD_CLONES: a function compiled three times, for x86-64-v4 (AVX-512), AVX2 and the
/// baseline, the version picked at run time. The loops so marked (bmode_simulator.cc,
/// doppler.cc, phantom_flow.cc) vectorise without reordering a sum, and their files are
/// compiled with -ffp-contract=off (sim/ultrasound/CMakeLists.txt: no a*b+c contracted into
/// FMA), so every version gives the same bits.

#define BIFURC_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
