#include "sim/ultrasound/bmode_simulator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "sim/ultrasound/simd_clones.h"

namespace bifurc {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Sum of the four bytes of x: Irwin-Hall(4), mean 510, variance 4 (256^2 - 1) / 12.
inline int ByteSum(uint32_t x) {
  const uint32_t pairs = (x & 0x00ff00ffu) + ((x >> 8) & 0x00ff00ffu);
  return static_cast<int>((pairs & 0xffffu) + (pairs >> 16));
}

// Scale so that each component has variance 1/2 (E|a|^2 = 1).
constexpr float kByteSumScale = 0.0047842f;  // sqrt(0.5 / 21845)

// A near-Gaussian circular complex number from a hash (components: centred byte sums).
inline void ComplexFromHash(uint64_t h, float* re, float* im) {
  *re = static_cast<float>(ByteSum(static_cast<uint32_t>(h)) - 510) * kByteSumScale;
  *im = static_cast<float>(ByteSum(static_cast<uint32_t>(h >> 32)) - 510) * kByteSumScale;
}

// lowbias32 (Chris Wellons' integer hash constants): a fast, well-mixed 32-bit hash.
inline uint32_t Mix32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// floor(x) for |x| < 2^30 through truncation of a shifted positive value below 2^31 (no libm
// call; a 32-bit conversion, so that loops over it vectorise).
inline int32_t FastFloor(double x) {
  constexpr double kShift = 1073741824.0;  // 2^30
  return static_cast<int32_t>(x + kShift) - (1 << 30);
}

// A column's nodes are consecutive table entries: node iy of the column with hash H is entry
// (H + iy) mod 2^15. The table holds kTablePad entries more, the first ones again, so that
// the four nodes around a sample are read from four consecutive entries without wrapping.
constexpr uint32_t kTablePad = 4;

// log2 for x > 0 via the exponent and the atanh series of the mantissa (|error| < 2e-5).
inline float FastLog2(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  const float e = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  bits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &bits, 4);
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  const float ln = 2.0f * s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
  return e + ln * 1.4426950408889634f;
}

constexpr int kWeightBins = 64;  // quantisation of the node fraction along y_L

// The hot loops are BIFURC_SIMD_CLONES (simd_clones.h): the same bits on every instruction set.

// The convolutions keep the sums of a block of kConvBlock samples in registers while the taps
// run over it: two 8-float vectors (GCC vector extension; split on targets without AVX),
// loaded and stored at any float alignment by Load8 / Store8 (memcpy: unaligned moves; through
// an under-aligned vector typedef, clang's sanitizer build emitted aligned moves that faulted).
typedef float Float8 __attribute__((vector_size(8 * sizeof(float))));
constexpr int kConvBlock = 16;
// By pointer and reference: a vector passed or returned by value outside the AVX clones would
// change the ABI (clang refuses it).
inline void Load8(Float8* v, const float* p) { std::memcpy(v, p, sizeof(*v)); }
inline void Store8(float* p, const Float8& v) { std::memcpy(p, &v, sizeof(v)); }

// One scanline through the complex axial kernel: out[j] = sum over k = -h..h, in that order,
// of c_k in[j - k] (c_k = cr[k + h] + i ci[k + h]), terms with j - k outside [0, n) left out;
// every sum starts from +0.
BIFURC_SIMD_CLONES void AxialLine(const float* __restrict cr, const float* __restrict ci, int h,
                                  const float* __restrict ir, const float* __restrict ii,
                                  float* __restrict orr, float* __restrict oi, int n) {
  // Near the ends: the taps that stay inside the line.
  auto edge = [&](int j) {
    float ar = 0.f, ai = 0.f;
    for (int k = -h; k <= h; ++k) {
      if (j - k < 0 || j - k >= n) continue;
      ar += cr[k + h] * ir[j - k] - ci[k + h] * ii[j - k];
      ai += cr[k + h] * ii[j - k] + ci[k + h] * ir[j - k];
    }
    orr[j] = ar;
    oi[j] = ai;
  };
  int j = 0;
  for (; j < std::min(h, n); ++j) edge(j);
  // Inside: every tap, kConvBlock samples at a time.
  for (; j + kConvBlock <= n - h; j += kConvBlock) {
    Float8 ar0 = {}, ai0 = {}, ar1 = {}, ai1 = {};
    for (int k = -h; k <= h; ++k) {
      const float hr = cr[k + h], hi = ci[k + h];
      Float8 sr0, si0, sr1, si1;
      Load8(&sr0, ir + j - k);
      Load8(&si0, ii + j - k);
      Load8(&sr1, ir + j + 8 - k);
      Load8(&si1, ii + j + 8 - k);
      ar0 += hr * sr0 - hi * si0;
      ai0 += hr * si0 + hi * sr0;
      ar1 += hr * sr1 - hi * si1;
      ai1 += hr * si1 + hi * sr1;
    }
    Store8(orr + j, ar0);
    Store8(oi + j, ai0);
    Store8(orr + j + 8, ar1);
    Store8(oi + j + 8, ai1);
  }
  for (; j < n; ++j) edge(j);
}

// out[j] = sum over m in [0, taps), in that order, of w[m] in_m[j] for real w and complex
// in_m = (src_re[m], src_im[m]); every sum starts from +0.
BIFURC_SIMD_CLONES void LateralLine(const float* __restrict w, const float* const* src_re,
                                    const float* const* src_im, int taps, float* __restrict orr,
                                    float* __restrict oi, int n) {
  int j = 0;
  for (; j + kConvBlock <= n; j += kConvBlock) {
    Float8 ar0 = {}, ai0 = {}, ar1 = {}, ai1 = {};
    for (int m = 0; m < taps; ++m) {
      Float8 r0, i0, r1, i1;
      Load8(&r0, src_re[m] + j);
      Load8(&i0, src_im[m] + j);
      Load8(&r1, src_re[m] + j + 8);
      Load8(&i1, src_im[m] + j + 8);
      ar0 += w[m] * r0;
      ai0 += w[m] * i0;
      ar1 += w[m] * r1;
      ai1 += w[m] * i1;
    }
    Store8(orr + j, ar0);
    Store8(oi + j, ai0);
    Store8(orr + j + 8, ar1);
    Store8(oi + j + 8, ai1);
  }
  for (; j < n; ++j) {
    float ar = 0.f, ai = 0.f;
    for (int m = 0; m < taps; ++m) {
      ar += w[m] * src_re[m][j];
      ai += w[m] * src_im[m][j];
    }
    orr[j] = ar;
    oi[j] = ai;
  }
}

// w[j] = a[j] * amp.
BIFURC_SIMD_CLONES void ScaleSpan(const float* __restrict a, float amp, float* __restrict w, int n) {
  for (int j = 0; j < n; ++j) w[j] = a[j] * amp;
}

// Whether some j has a[j] * amp != 0 and a NaN factor[j] (a texture factor not computed yet).
BIFURC_SIMD_CLONES bool AnyFactorMissing(const float* __restrict a, float amp, const float* __restrict factor, int n) {
  int missing = 0;
  for (int j = 0; j < n; ++j) missing |= (a[j] * amp != 0.f) & std::isnan(factor[j]);
  return missing != 0;
}

// w[j] = (a[j] * amp) * factor[j], 0 where a[j] * amp is 0 (whatever factor[j] holds there).
BIFURC_SIMD_CLONES void TexturedSpan(const float* __restrict a, float amp, const float* __restrict factor,
                                     float* __restrict w, int n) {
  for (int j = 0; j < n; ++j) {
    const float wa = a[j] * amp, f = factor[j];
    w[j] = wa != 0.f ? wa * f : 0.f;
  }
}

// The speckle lattice seen along one scanline: sample j lies at lattice coordinates
// (gx0 + j gdx, gy0 + j gdy, gz0 + j gdz) (x, z rounded to the nearest node by the caller's
// + 0.5; y the column coordinate).
struct SpeckleRay {
  double gx0, gdx, gy0, gdy, gz0, gdz;
  uint32_t seed32;
};

// Column hash of lattice node (ix, iz) (BModeSimulator::ColumnHash).
inline uint32_t ColumnHashOf(int32_t ix, int32_t iz, uint32_t seed32) {
  return Mix32(static_cast<uint32_t>(ix) * 0x8da6b343U ^ static_cast<uint32_t>(iz) * 0xd8163841U ^ seed32);
}

// The scatterer sum of the four column nodes from table index k0 (the next four entries),
// weighted by w0..w3: (w0 t0 + w2 t2) + (w1 t1 + w3 t3), real and imaginary parts alike.
// From the eight floats of the four entries times (w0, w0, w1, w1, w2, w2, w3, w3).
__attribute__((always_inline)) inline void ColumnSum(const float* __restrict entries, const float* __restrict w8,
                                                     float* sr, float* si) {
  Float8 t, wv;
  Load8(&t, entries);
  Load8(&wv, w8);
  const Float8 p = t * wv;
  *sr = (p[0] + p[4]) + (p[2] + p[6]);
  *si = (p[1] + p[5]) + (p[3] + p[7]);
}

// sums[i] for i < 2 n: ColumnSum's (sr, si) of table index k0 = i / 2, interleaved, for weights
// w0..w3: the same operations in the same order (so the same bits).
BIFURC_SIMD_CLONES void ColumnSums(const float* __restrict table, float w0, float w1, float w2, float w3,
                                   float* __restrict sums, uint32_t n) {
  for (uint32_t i = 0; i < 2 * n; ++i)
    sums[i] = (w0 * table[i] + w2 * table[i + 4]) + (w1 * table[i + 2] + w3 * table[i + 6]);
}

// hash[j] = the column hash of sample j of the ray (its nearest (x, z) lattice node).
BIFURC_SIMD_CLONES void ColumnHashes(const SpeckleRay& g, uint32_t* __restrict hash, int n) {
  for (int j = 0; j < n; ++j)
    hash[j] = ColumnHashOf(FastFloor(g.gx0 + j * g.gdx), FastFloor(g.gz0 + j * g.gdz), g.seed32);
}

// SpeckleSum's branch for a scanline at constant y_L, from the column sums of its weights and
// the column hashes of its samples: re[j] += w[j] sr, im likewise, with (sr, si) = sums[2 k0 ..]
// (the same bits).
BIFURC_SIMD_CLONES void SpeckleSumFromColumns(const SpeckleRay& g, const uint32_t* __restrict hash,
                                              const float* __restrict sums, const float* __restrict w,
                                              float* __restrict re, float* __restrict im, int n) {
  constexpr uint32_t kMask = (1u << 15) - 1;
  const uint32_t dk = static_cast<uint32_t>(FastFloor(g.gy0) - 1);
  for (int j = 0; j < n; ++j) {
    const uint32_t k0 = (hash[j] + dk) & kMask;
    re[j] += w[j] * sums[2 * k0];
    im[j] += w[j] * sums[2 * k0 + 1];
  }
}

// re[j] += w[j] s_j, im likewise, where s_j is the scatterer sum of sample j: with `columns`,
// the four nodes iy0 - 1 .. iy0 + 2 of its y column weighted by wtable[q] (q the fraction of
// gy past iy0 in kWeightBins bins) and summed in that order, else the node at floor(gy).
// `table` holds the scatterer table interleaved (re, im). A zero w[j] adds an exact +-0.
BIFURC_SIMD_CLONES void SpeckleSum(const SpeckleRay& g, bool columns, const float* __restrict table,
                                   const float* __restrict wtable8, const float* __restrict w,
                                   float* __restrict re, float* __restrict im, int n) {
  constexpr uint32_t kMask = (1u << 15) - 1;
  if (columns) {
    // The table index and weight bin of each sample (vectorised), then the sums.
    constexpr int kChunk = 64;
    uint32_t k0[kChunk];
    int q[kChunk];
    for (int j0 = 0; j0 < n; j0 += kChunk) {
      const int m = std::min(kChunk, n - j0);
      for (int c = 0; c < m; ++c) {
        const int j = j0 + c;
        const uint32_t h = ColumnHashOf(FastFloor(g.gx0 + j * g.gdx), FastFloor(g.gz0 + j * g.gdz), g.seed32);
        const double gy = g.gy0 + j * g.gdy;
        const int32_t iy0 = FastFloor(gy);
        q[c] = 8 * std::min(kWeightBins - 1, static_cast<int>((gy - iy0) * kWeightBins));
        k0[c] = (h + static_cast<uint32_t>(iy0 - 1)) & kMask;
      }
      for (int c = 0; c < m; ++c) {
        float sr, si;
        ColumnSum(table + 2 * k0[c], wtable8 + q[c], &sr, &si);
        re[j0 + c] += w[j0 + c] * sr;
        im[j0 + c] += w[j0 + c] * si;
      }
    }
  } else {
    for (int j = 0; j < n; ++j) {
      const uint32_t h = ColumnHashOf(FastFloor(g.gx0 + j * g.gdx), FastFloor(g.gz0 + j * g.gdz), g.seed32);
      const uint32_t k = (h + static_cast<uint32_t>(FastFloor(g.gy0 + j * g.gdy))) & kMask;
      re[j] += w[j] * table[2 * k];
      im[j] += w[j] * table[2 * k + 1];
    }
  }
}

// p[j] = |(s[j] + nrms n_j) tgc[j]|^2 for complex s = (sr, si), n_j the circular complex noise
// of hash key Mix64((first_key + j) ^ salt) (none when nrms is 0).
BIFURC_SIMD_CLONES void EnvelopeLine(const float* __restrict sr, const float* __restrict si,
                                     const float* __restrict tgc, float nrms, uint64_t first_key,
                                     uint64_t salt, float* __restrict p, int n) {
  if (nrms > 0) {
    for (int j = 0; j < n; ++j) {
      const uint64_t h = Mix64((first_key + j) ^ salt);
      const float nr = static_cast<float>(ByteSum(static_cast<uint32_t>(h)) - 510) * kByteSumScale * nrms;
      const float ni = static_cast<float>(ByteSum(static_cast<uint32_t>(h >> 32)) - 510) * kByteSumScale * nrms;
      const float g = tgc[j];
      const float a = (sr[j] + nr) * g, b = (si[j] + ni) * g;
      p[j] = a * a + b * b;
    }
  } else {
    for (int j = 0; j < n; ++j) {
      const float g = tgc[j];
      const float a = (sr[j] + 0.f) * g, b = (si[j] + 0.f) * g;
      p[j] = a * a + b * b;
    }
  }
}

// db[j] = 10 log10(max(p[j], 1e-30)) for p[j] >= 0 (the max taken on the bit patterns, which
// order non-negative floats as their values, so that the loop stays branch-free).
BIFURC_SIMD_CLONES void PowerToDb(const float* __restrict p, float* __restrict db, int n) {
  constexpr float kTenLog10Of2 = 3.0102999566398120f;
  constexpr uint32_t kFloorBits = 0x0da24260u;  // 1e-30f
  for (int j = 0; j < n; ++j) {
    uint32_t bits;
    std::memcpy(&bits, p + j, 4);
    bits = std::max(bits, kFloorBits);
    float x;
    std::memcpy(&x, &bits, 4);
    db[j] = kTenLog10Of2 * FastLog2(x);
  }
}

// att[k] = a p[k + 1] tt for k < n: the two-way loss along a run of one tissue from its step
// loss's powers p.
BIFURC_SIMD_CLONES void AttenuationRun(double a, const double* __restrict p, double tt, float* __restrict att, int n) {
  for (int k = 0; k < n; ++k) att[k] = static_cast<float>(a * p[k + 1] * tt);
}

// out[v] = (sum over a < ky, b < kx, in that order, of in[b * stride + v * ky + a]) / (kx ky):
// the area average of a block of kx lines by ky samples (lines `stride` apart), summed as
// cv::resize's INTER_AREA sums a whole-factor block, so the same floats.
BIFURC_SIMD_CLONES void AreaLine(const float* __restrict in, size_t stride, int kx, int ky, float* __restrict out,
                                 int n) {
  const float inv = 1.0f / static_cast<float>(kx * ky);
  if (kx == 1 && ky == 2) {
    for (int v = 0; v < n; ++v) out[v] = (in[2 * v] + in[2 * v + 1]) * inv;
    return;
  }
  for (int v = 0; v < n; ++v) {
    float sum = 0;
    for (int a = 0; a < ky; ++a)
      for (int b = 0; b < kx; ++b) sum += in[b * stride + static_cast<size_t>(v) * ky + a];
    out[v] = sum * inv;
  }
}

}  // namespace

const char* BModeTimings::Name(int stage) {
  static const char* kNames[] = {"ray_cast", "attenuation", "speckle", "psf_axial", "psf_lateral",
                                 "envelope", "compression", "resample", "mask"};
  return stage >= 0 && stage < kNumStages ? kNames[stage] : "?";
}

BModeSimulator::BModeSimulator(const ProbeConfig& probe, const UltrasoundConfig& config,
                               uint64_t seed)
    : probe_(probe), config_(config), geo_(MakeProbeGeometry(probe)), seed_(seed) {
  const auto& ph = config_.physics;
  two_k_ = 4 * M_PI / geo_.wavelength_m;
  node_c_ = config_.speckle_cell_mm * 1e-3;
  const double sigma_e = geo_.elevation_fwhm_m * kFwhmToSigma;
  // Elevation columns: nodes 1.2 sigma apart along y_L sample the Gaussian slice profile
  // finely enough that the summed energy and the plane-to-plane correlation have < 1 % ripple.
  node_dy_ = ph.elevation ? 1.2 * sigma_e : node_c_;

  // Axial kernel: Gaussian envelope (sigma from the axial FWHM) times the carrier at 2 k z,
  // unit energy.
  const double sa = geo_.axial_fwhm_m * kFwhmToSigma;
  ha_ = std::max(1, static_cast<int>(std::lround(3 * sa / geo_.sample_spacing_m)));
  double energy = 0;
  std::vector<double> g(2 * ha_ + 1);
  for (int d = -ha_; d <= ha_; ++d) {
    const double z = d * geo_.sample_spacing_m;
    g[d + ha_] = std::exp(-z * z / (2 * sa * sa));
    energy += g[d + ha_] * g[d + ha_];
  }
  axial_re_.resize(g.size());
  axial_im_.resize(g.size());
  for (int d = -ha_; d <= ha_; ++d) {
    const double z = d * geo_.sample_spacing_m;
    const double v = g[d + ha_] / std::sqrt(energy);
    axial_re_[d + ha_] = static_cast<float>(v * std::cos(two_k_ * z));
    axial_im_[d + ha_] = static_cast<float>(v * std::sin(two_k_ * z));
  }
  const double axial_peak = 1 / std::sqrt(energy);
  // Lateral kernel: Gaussian from the F-number, unit energy.
  const double sl = geo_.lateral_fwhm_m * kFwhmToSigma;
  hl_ = std::max(1, static_cast<int>(std::lround(3 * sl / geo_.line_spacing_m)));
  lateral_.resize(2 * hl_ + 1);
  double le = 0, lsum = 0;
  for (int d = -hl_; d <= hl_; ++d) {
    const double x = d * geo_.line_spacing_m;
    const double v = std::exp(-x * x / (2 * sl * sl));
    lateral_[d + hl_] = static_cast<float>(v);
    le += v * v;
  }
  for (auto& v : lateral_) {
    v = static_cast<float>(v / std::sqrt(le));
    lsum += v;
  }
  // Deterministic reflectors are deposited so that a flat interface (summed across lines)
  // peaks at r * interface_amp and a point target at amplitude * interface_amp.
  interface_amp_ = std::pow(10.0, config_.interface_gain_db / 20) / (axial_peak * lsum);
  point_amp_ = std::pow(10.0, config_.interface_gain_db / 20) / (axial_peak * lateral_[hl_]);

  // Tissue tables.
  const double f_mhz = probe_.center_frequency_mhz;
  const double step_cm = geo_.sample_spacing_m * 100;
  for (int t = 0; t < kNumTissues; ++t) {
    const TissueProperties& p = Properties(static_cast<Tissue>(t));
    scatter_amp_[t] = ph.speckle ? static_cast<float>(std::pow(10.0, p.scatter_db / 20)) : 0.f;
    step_atten_[t] =
        ph.attenuation ? static_cast<float>(std::pow(10.0, -2 * p.attenuation_db_cm_mhz * f_mhz * step_cm / 20))
                       : 1.f;
    impedance_[t] = p.impedance_mrayl;
    shadows_[t] = p.shadows;
  }
  // Powers 0..ns of each tissue's two-way loss per sample.
  atten_powers_.resize(static_cast<size_t>(kNumTissues) * (geo_.num_samples + 1));
  for (int t = 0; t < kNumTissues; ++t) {
    double* p = atten_powers_.data() + static_cast<size_t>(t) * (geo_.num_samples + 1);
    p[0] = 1;
    for (int k = 1; k <= geo_.num_samples; ++k) p[k] = p[k - 1] * step_atten_[t];
  }
  // Realism (docs/ultrasound.md "Realism"): bright walls, lumen haze, texture,
  // reverberation and edge shadows.
  const RealismConfig& rc = config_.realism;
  if (rc.enabled && ph.speckle) {
    const ArtefactsConfig& ac = rc.artefacts;
    const int wall = static_cast<int>(Tissue::kVesselWall), blood = static_cast<int>(Tissue::kBlood);
    scatter_amp_[wall] *= static_cast<float>(std::pow(10.0, ac.wall_echo_db / 20));
    scatter_amp_[blood] = std::max(scatter_amp_[blood], static_cast<float>(std::pow(10.0, ac.lumen_haze_db / 20)));
    textured_[static_cast<int>(Tissue::kMuscle)] = ac.muscle_fibre_db > 0;
    textured_[static_cast<int>(Tissue::kFat)] = ac.fat_septa_db > 0;
    textured_[static_cast<int>(Tissue::kNerve)] = true;
  }
  for (int t = 0; t < kNumTissues; ++t) texture_slot_[t] = textured_[t] ? num_texture_slots_++ : -1;
  static std::atomic<uint64_t> instances{0};
  instance_ = ++instances;
  texture_amp_.resize(static_cast<size_t>(2 * kTextureDbRange * kTextureStepsPerDb) + 1);
  for (size_t q = 0; q < texture_amp_.size(); ++q)
    texture_amp_[q] = static_cast<float>(std::pow(10.0, (q / kTextureStepsPerDb - kTextureDbRange) / 20));
  if (rc.enabled) {
    const ArtefactsConfig& ac = rc.artefacts;
    edge_shadow_ = ph.transmission_loss ? ac.edge_shadow : 0;
    edge_shadow_sin_ = std::sin(ac.edge_shadow_deg * M_PI / 180);
    for (Tissue t : {Tissue::kVesselWall, Tissue::kBlood, Tissue::kLymphNode, Tissue::kPhantomFluid})
      edge_shadowing_[static_cast<int>(t)] = true;
    reverb_bounces_ = ph.interface_echoes ? ac.reverberation_bounces : 0;
    reverb_gain_ = std::pow(10.0, ac.reverberation_db / 20);
    reverb_depth_m_ = ac.reverberation_depth_mm * 1e-3;
  }

  // The needle's comet tail (CometTail): a round trip in steel shown at the scanner's speed.
  steel_depth_scale_ = probe_.speed_of_sound_m_s / Properties(Tissue::kSteel).speed_of_sound_m_s;

  // Scatterer table: kTableSize circular complex values with E|a|^2 = 1, from the seed.
  table_.resize(2 * (kTableSize + kTablePad));
  const uint64_t tsalt = Mix64(seed_ * 2 + 1);
  for (uint32_t k = 0; k < kTableSize; ++k) ComplexFromHash(Mix64(k ^ tsalt), &table_[2 * k], &table_[2 * k + 1]);
  std::copy(table_.begin(), table_.begin() + 2 * kTablePad, table_.begin() + 2 * kTableSize);
  seed32_ = static_cast<uint32_t>(Mix64(seed_ * 2 + 3));

  noise_rms_ = ph.noise ? std::pow(10.0, config_.noise_db / 20) : 0;
  tgc_.resize(geo_.num_samples);
  for (int j = 0; j < geo_.num_samples; ++j) {
    const double depth_cm = std::max(0.0, geo_.SampleY(j)) * 100;
    const double db = config_.gain_db + (ph.tgc ? config_.tgc_db_per_cm * depth_cm : 0.0);
    tgc_[j] = static_cast<float>(std::pow(10.0, db / 20));
  }
}

const TissueProperties& BModeSimulator::Properties(Tissue t) const {
  const MaterialsConfig& m = config_.materials;
  switch (t) {
    case Tissue::kGel: return m.gel;
    case Tissue::kWater: return m.water;
    case Tissue::kAir: return m.air;
    case Tissue::kSkin: return m.skin;
    case Tissue::kFat: return m.fat;
    case Tissue::kMuscle: return m.muscle;
    case Tissue::kVesselWall: return m.vessel_wall;
    case Tissue::kBlood: return m.blood;
    case Tissue::kBone: return m.bone;
    case Tissue::kPlaque: return m.plaque;
    case Tissue::kPhantomSkin: return m.phantom_skin;
    case Tissue::kPhantomGel: return m.phantom_gel;
    case Tissue::kPhantomFluid: return m.phantom_fluid;
    case Tissue::kPhantomInclusion: return m.phantom_inclusion;
    case Tissue::kLymphNode: return m.lymph_node;
    case Tissue::kNodeHilum: return m.node_hilum;
    case Tissue::kNerve: return m.nerve;
    case Tissue::kFascia: return m.fascia;
    case Tissue::kSteel: return m.steel;
  }
  BIFURC_CHECK_MSG(false, "unknown tissue " << static_cast<int>(t));
}

uint32_t BModeSimulator::ColumnHash(int32_t ix, int32_t iz) const {
  return Mix32(static_cast<uint32_t>(ix) * 0x8da6b343U ^ static_cast<uint32_t>(iz) * 0xd8163841U ^ seed32_);
}

std::complex<float> BModeSimulator::ScattererAt(int32_t ix, int32_t iy, int32_t iz) const {
  const uint32_t k = (ColumnHash(ix, iz) + static_cast<uint32_t>(iy)) & (kTableSize - 1);
  return {table_[2 * k], table_[2 * k + 1]};
}

namespace {

// Smooth value noise in [-1, 1] on the unit lattice of (u, v), keyed by `salt`.
inline float ValueNoise(double u, double v, uint32_t salt) {
  const int32_t i = FastFloor(u), k = FastFloor(v);
  const float fu = static_cast<float>(u - i), fv = static_cast<float>(v - k);
  auto node = [&](int32_t a, int32_t b) {
    return static_cast<float>(Mix32(static_cast<uint32_t>(a) * 0x8da6b343U ^ static_cast<uint32_t>(b) * 0xd8163841U ^ salt)) *
               (2.0f / 4294967296.0f) - 1.0f;
  };
  const float su = fu * fu * (3 - 2 * fu), sv = fv * fv * (3 - 2 * fv);
  const float a = node(i, k) + su * (node(i + 1, k) - node(i, k));
  const float b = node(i, k + 1) + su * (node(i + 1, k + 1) - node(i, k + 1));
  return a + sv * (b - a);
}

// Cellular (Worley) noise on the unit lattice: F2 - F1, the distance of (u, v) from the
// nearest cell boundary (times two), 0 on a boundary.
inline float CellEdge(double u, double v, uint32_t salt) {
  const int32_t i = FastFloor(u), k = FastFloor(v);
  float f1 = 1e9f, f2 = 1e9f;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b) {
      const uint32_t h = Mix32(static_cast<uint32_t>(i + a) * 0x8da6b343U ^ static_cast<uint32_t>(k + b) * 0xd8163841U ^ salt);
      const float px = static_cast<float>(i + a) + static_cast<float>(h & 0xffffu) * (1.0f / 65536.0f);
      const float pz = static_cast<float>(k + b) + static_cast<float>(h >> 16) * (1.0f / 65536.0f);
      const float dx = px - static_cast<float>(u), dz = pz - static_cast<float>(v);
      const float d = dx * dx + dz * dz;  // squared until the end
      // Nearer than the nearest: it becomes the nearest, the nearest the second; else nearer
      // than the second: the second (selects, so that loops over samples vectorise).
      const bool nearest = d < f1, second = d < f2;
      f2 = nearest ? f1 : second ? d : f2;
      f1 = nearest ? d : f1;
    }
  return std::sqrt(f2) - std::sqrt(f1);
}

// static_cast<int>(std::lround(x)) clamped to [0, hi], without the libm call: for x >= 0 the
// integer part plus one when the (exactly computed) fraction is >= 0.5, i.e. half away from
// zero as lround; lround of a negative x (or NaN) is <= 0 and clamps to 0, as here (x >= 0 is
// false for NaN). Selects only, so that loops over samples vectorise; hi < 2^24 (exact as a float).
inline int RoundClamped(float x, int hi) {
  float xc = x >= 0 ? x : 0.f;
  xc = xc < static_cast<float>(hi) ? xc : static_cast<float>(hi);
  const int r = static_cast<int>(xc);
  return std::min(hi, r + static_cast<int>(xc - static_cast<float>(r) >= 0.5f));
}

// A Gaussian-like bump, 1 at 0, about exp(-e^2) (1 / (1 + e^2 + e^4 / 2): no libm call).
inline float Bump(float e) {
  const float e2 = e * e;
  return 1.0f / (1.0f + e2 * (1.0f + 0.5f * e2));
}

// The texture factors of samples j0 .. j1 - 1 of a line, sample j at (x0 + j dx, z0 + j dz):
// TextureAt's arithmetic for one tissue, in loops over samples the compiler vectorises (the
// same bits as TextureAt). db -> amplitude through `amp` (entries 0..hi; `range` dB either side in
// `steps` per dB), as TextureAt.
BIFURC_SIMD_CLONES void MuscleFactors(double x0, double dx, double z0, double dz, uint32_t salt, float gain,
                                      float range, float steps, const float* __restrict amp, int hi, float* __restrict factor, int j0, int j1) {
  for (int j = j0; j < j1; ++j) {
    const double x = x0 + j * dx, z = z0 + j * dz;
    const float db = gain * ValueNoise(x * (1 / 1.5e-3), z * (1 / 0.35e-3), salt);
    factor[j] = amp[RoundClamped((db + range) * steps, hi)];
  }
}

// db = scale (Bump(CellEdge(x / cell, z / cell) / width) - offset) + shift: fat (scale = septa
// dB, offset 0.3, shift 0) and nerve (scale 16, offset 0, shift -8), as TextureAt.
BIFURC_SIMD_CLONES void CellFactors(double x0, double dx, double z0, double dz, double cell, uint32_t salt,
                                    float width, float scale, float offset, float shift, float range, float steps,
                                    const float* __restrict amp, int hi, float* __restrict factor, int j0, int j1) {
  for (int j = j0; j < j1; ++j) {
    const double x = x0 + j * dx, z = z0 + j * dz;
    const float e = CellEdge(x / cell, z / cell, salt) / width;
    const float db = scale * (Bump(e) - offset) + shift;
    factor[j] = amp[RoundClamped((db + range) * steps, hi)];
  }
}

}  // namespace

float BModeSimulator::TextureAt(int t, double x, double z) const {
  float factor;
  TextureFactors(t, x, 0.0, z, 0.0, &factor, 0, 1);
  return factor;
}

void BModeSimulator::TextureFactors(int t, double x0, double dx, double z0, double dz, float* factor, int j0,
                                    int j1) const {
  const ArtefactsConfig& ac = config_.realism.artefacts;
  // dB -> amplitude through the table (kTextureDbRange dB either side, 0.03 dB steps).
  const int hi = static_cast<int>(texture_amp_.size()) - 1;
  const float* amp = texture_amp_.data();
  if (t == static_cast<int>(Tissue::kMuscle)) {
    // Streaky fibre texture (transverse view: bundles wider than deep), two octaves, rms ~ 1.
    MuscleFactors(x0, dx, z0, dz, seed32_ ^ 0x51u, static_cast<float>(ac.muscle_fibre_db * 2.4), kTextureDbRange,
                  kTextureStepsPerDb, amp, hi, factor, j0, j1);
  } else if (t == static_cast<int>(Tissue::kFat)) {
    // Hypoechoic lobules separated by bright septa.
    CellFactors(x0, dx, z0, dz, ac.fat_lobule_mm * 1e-3, seed32_ ^ 0x53u, 0.15f, static_cast<float>(ac.fat_septa_db),
                0.3f, 0.f, kTextureDbRange, kTextureStepsPerDb, amp, hi, factor, j0, j1);
  } else if (t == static_cast<int>(Tissue::kNerve)) {
    // Honeycomb: dark fascicles in bright epineurium.
    CellFactors(x0, dx, z0, dz, ac.nerve_fascicle_mm * 1e-3, seed32_ ^ 0x54u, 0.25f, 16.f, 0.f, -8.f, kTextureDbRange,
                kTextureStepsPerDb, amp, hi, factor, j0, j1);
  } else {
    const float none = amp[RoundClamped(kTextureDbRange * kTextureStepsPerDb, hi)];  // 0 dB
    for (int j = j0; j < j1; ++j) factor[j] = none;
  }
}

// The comet tail of a needle (docs/ultrasound.md, "The needle in the images"): the pulse that
// entered the shaft reverberates between its walls, and each round trip sends part of it back
// through the near wall. Echo k (k = 1, 2, ...) follows the far-wall echo `amp_back` by k round
// trips in steel, shown at the scanner's speed: k * chord * c_probe / c_steel deeper, with
// amplitude amp_back (r^2 g^2 s)^k, r the far wall's reflection coefficient, g the specular lobe's
// angle factor of the far wall (a round trip adds two reflections at that angle: a shaft steep to
// the beam sends its reverberation away from the probe; r2 = r^2 g^2; the near wall is taken as
// the same tissue and angle) and s the steel's two-way loss over the chord; until it falls 60 dB
// below the far-wall echo or leaves the line.
void BModeSimulator::CometTail(double back_m, double chord_m, double amp_back, double r2, float* re, float* im) const {
  const int ns = geo_.num_samples;
  const double dz = geo_.sample_spacing_m;
  const double spacing = chord_m * steel_depth_scale_;
  if (!(spacing > 0)) return;
  const double factor = r2 * std::pow(step_atten_[kSteelIndex], chord_m / dz);
  double g = 1;
  for (int k = 1; k <= kMaxTailEchoes; ++k) {
    g *= factor;
    if (g < 1e-3) break;
    const double dist = back_m + k * spacing;
    const int jb = static_cast<int>(std::lround(dist / dz - 0.5));
    if (jb < 0 || jb >= ns) break;
    const double pb = two_k_ * ((jb + 0.5) * dz - dist);
    re[jb] += static_cast<float>(g * amp_back * std::cos(pb));
    im[jb] += static_cast<float>(g * amp_back * std::sin(pb));
  }
}

void BModeSimulator::MarchLine(const AcousticScene& scene, const Eigen::Vector3d& o,
                               const Eigen::Vector3d& d, int line, BModeWorkspace* ws) const {
  const auto& ph = config_.physics;
  const int ns = geo_.num_samples;
  const double dz = geo_.sample_spacing_m;
  float* att = ws->att.data() + static_cast<size_t>(line) * ns;
  float* re = ws->re.data() + static_cast<size_t>(line) * ns;
  float* im = ws->im.data() + static_cast<size_t>(line) * ns;
  const std::vector<Interface>& hits = ws->hits;
  const double lobe = config_.specular_lobe_deg * M_PI / 180;
  const double kd = config_.diffuse_fraction;

  int m = static_cast<int>(scene.TissueAt(o));
  ws->tissue_runs.clear();
  double a = 1, t_trans = 1;
  size_t h = 0;
  double steel_entry = -1;  // where the ray entered a needle's steel (the comet tail's chord)
  for (int j = 0; j < ns; ++j) {
    const double t = (j + 0.5) * dz;
    // Interfaces crossed before this sample: echo, then transmission loss.
    while (h < hits.size() && hits[h].distance_m <= t) {
      const Interface& hit = hits[h++];
      const int before = static_cast<int>(hit.before), after = static_cast<int>(hit.after);
      const double z1 = impedance_[before], z2 = impedance_[after];
      const double r = (z2 - z1) / (z2 + z1);
      if (ph.interface_echoes && t_trans > 0) {
        const double c = std::min(1.0, std::abs(hit.normal_L.dot(d)));
        const double theta = std::acos(c);
        const double angle = (1 - kd) * std::exp(-theta * theta / (2 * lobe * lobe)) + kd * c;
        const double amp = r * angle * interface_amp_ * a * t_trans;
        const int j0 = std::clamp(static_cast<int>(std::lround(hit.distance_m / dz - 0.5)), 0, ns - 1);
        const double phase = two_k_ * ((j0 + 0.5) * dz - hit.distance_m);
        re[j0] += static_cast<float>(amp * std::cos(phase));
        im[j0] += static_cast<float>(amp * std::sin(phase));
        // Reverberation: echoes of shallow interfaces bounce between them and the probe face
        // and return again at multiples of their depth.
        if (hit.distance_m < reverb_depth_m_) {
          double g = 1;
          for (int b = 1; b <= reverb_bounces_; ++b) {
            g *= reverb_gain_;
            const double dist = (b + 1) * hit.distance_m;
            const int jb = static_cast<int>(std::lround(dist / dz - 0.5));
            if (jb < 0 || jb >= ns) break;
            const double pb = two_k_ * ((jb + 0.5) * dz - dist);
            re[jb] += static_cast<float>(g * amp * std::cos(pb));
            im[jb] += static_cast<float>(g * amp * std::sin(pb));
          }
        }
        // Comet tail: leaving a needle's steel, the pulse reverberates between the shaft's walls.
        if (before == kSteelIndex && steel_entry >= 0) CometTail(hit.distance_m, hit.distance_m - steel_entry, amp, r * r * angle * angle, re, im);
      }
      if (ph.transmission_loss) {
        t_trans *= 1 - r * r;
        if (shadows_[after]) t_trans = 0;
        // Edge (refraction) shadow: a ray entering or leaving a lumen at grazing incidence is
        // bent away, so less energy continues below the vessel's lateral edges.
        if (edge_shadow_ > 0 && edge_shadowing_[after] != edge_shadowing_[before]) {
          const double c = std::abs(hit.normal_L.dot(d));
          if (c < edge_shadow_sin_) t_trans *= 1 - edge_shadow_ * (1 - c / edge_shadow_sin_);
        }
      }
      if (after == kSteelIndex && before != kSteelIndex) steel_entry = hit.distance_m;
      m = after;
    }
    // The samples up to the next interface: one tissue, one transmission factor.
    // j1: the first later sample whose centre lies at or beyond the next interface (ns if
    // none), found from its estimate by the exact test, which is monotonic in j1.
    int j1 = ns;
    if (h < hits.size()) {
      const double next = hits[h].distance_m;
      auto reached = [&](int k) { return next <= (k + 0.5) * dz; };
      const double guess = std::floor(next / dz - 0.5);
      j1 = guess > j + 1 ? (guess < ns ? static_cast<int>(guess) : ns) : j + 1;
      while (j1 > j + 1 && reached(j1 - 1)) --j1;
      while (j1 < ns && !reached(j1)) ++j1;
    }
    // a s^(k - j + 1) at sample k, from the powers of this tissue's step loss (independent
    // products instead of a chain of dependent ones).
    AttenuationRun(a, atten_powers_.data() + static_cast<size_t>(m) * (ns + 1), t_trans, att + j, j1 - j);
    a *= atten_powers_[static_cast<size_t>(m) * (ns + 1) + (j1 - j)];
    ws->tissue_runs.push_back({j, j1, m});
    j = j1 - 1;
  }
}

void BModeSimulator::SpeckleLine(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int line,
                                 const std::vector<std::array<float, 4>>& wtable,
                                 const std::vector<float>& wtable8, BModeWorkspace* ws) const {
  const int ns = geo_.num_samples;
  const double dz = geo_.sample_spacing_m;
  const float* att = ws->att.data() + static_cast<size_t>(line) * ns;
  float* re = ws->re.data() + static_cast<size_t>(line) * ns;
  float* im = ws->im.data() + static_cast<size_t>(line) * ns;
  const bool columns = config_.physics.elevation;
  // Lattice coordinates of sample j: g = (o + (j + 0.5) dz d) / spacing (+ 0.5: nearest node).
  const double gx0 = (o.x() + 0.5 * dz * d.x()) / node_c_ + 0.5, gdx = dz * d.x() / node_c_;
  const double gz0 = (o.z() + 0.5 * dz * d.z()) / node_c_ + 0.5, gdz = dz * d.z() / node_c_;
  const double gy0 = (o.y() + 0.5 * dz * d.y()) / node_dy_ + (columns ? 0.0 : 0.5),
               gdy = dz * d.y() / node_dy_;
  const double px0 = o.x() + 0.5 * dz * d.x(), pdx = dz * d.x();
  const double pz0 = o.z() + 0.5 * dz * d.z(), pdz = dz * d.z();
  // The texture factors of this line's samples, kept from an earlier frame when this simulator
  // sampled the same x_L, z_L there (BModeWorkspace::texture).
  const int slots = num_texture_slots_;
  float* texture = slots > 0 ? ws->texture.data() + static_cast<size_t>(line) * ns * slots : nullptr;
  const std::array<double, 4> key{px0, pdx, pz0, pdz};
  if (ws->line_owner[line] != instance_ || std::memcmp(ws->line_key[line].data(), key.data(), sizeof(key)) != 0) {
    if (texture != nullptr)
      std::fill(texture, texture + static_cast<size_t>(ns) * slots, std::numeric_limits<float>::quiet_NaN());
    ws->column_hash_valid[line] = 0;
    ws->line_owner[line] = instance_;
    ws->line_key[line] = key;
  }
  // Per sample: the two-way loss times the tissue's scatter amplitude and texture factor,
  // over the runs of one tissue (MarchLine's; two neighbouring runs of one tissue give the same
  // weights as one).
  float* w = ws->speckle_weight.data();
  for (const auto& [j0, j1, m] : ws->tissue_runs) {
    const float amp = scatter_amp_[m];
    if (!textured_[m]) {
      ScaleSpan(att + j0, amp, w + j0, j1 - j0);
    } else {
      float* factor = texture + static_cast<size_t>(texture_slot_[m]) * ns;
      // A factor depends on the sample's x_L, z_L alone: a run missing some gets all of them
      // (those it had again, the same values), in one vectorised loop.
      if (AnyFactorMissing(att + j0, amp, factor + j0, j1 - j0)) TextureFactors(m, px0, pdx, pz0, pdz, factor, j0, j1);
      TexturedSpan(att + j0, amp, factor + j0, w + j0, j1 - j0);
    }
  }
  const SpeckleRay ray{gx0, gdx, gy0, gdy, gz0, gdz, seed32_};
  if (columns && gdy == 0) {
    // One set of column weights for the whole line, and for every line of an untilted frame:
    // their sums per table index once (ColumnSums, kept in the workspace while the weights
    // stay), then one read per sample.
    const int32_t iy0 = FastFloor(gy0);
    const int q = std::min(kWeightBins - 1, static_cast<int>((gy0 - iy0) * kWeightBins));
    const std::array<float, 4>& wq = wtable[q];
    if (ws->column_sums_owner != instance_ || std::memcmp(ws->column_sums_key.data(), wq.data(), sizeof(wq)) != 0) {
      ws->column_sums.resize(2 * kTableSize);
      ColumnSums(table_.data(), wq[0], wq[1], wq[2], wq[3], ws->column_sums.data(), kTableSize);
      ws->column_sums_owner = instance_;
      ws->column_sums_key = wq;
    }
    // The column hashes of this line's samples, kept from an earlier frame when this simulator
    // sampled the same x_L, z_L there (the line's key, above).
    uint32_t* hash = ws->column_hash.data() + static_cast<size_t>(line) * ns;
    if (!ws->column_hash_valid[line]) {
      ColumnHashes(ray, hash, ns);
      ws->column_hash_valid[line] = 1;
    }
    SpeckleSumFromColumns(ray, hash, ws->column_sums.data(), w, re, im, ns);
    return;
  }
  SpeckleSum(ray, columns, table_.data(), wtable8.data(), w, re, im, ns);
}

// The synthesizer's kernel: every stage of one frame (ray cast, march, speckle, point
// targets, axial PSF; then, as soon as its neighbours are through the axial PSF, a line's
// lateral PSF, envelope and log compression; last the output image), line by line, so that a
// line's buffers are still in the cache when its next stage reads them. Each stage does the
// same arithmetic in the same order as one pass over the whole frame would (the per-stage times
// in BModeTimings are taken here).
void BModeSimulator::Render(const AcousticScene& scene, const Eigen::Isometry3d& X_LI,
                            uint64_t frame_index, const RenderOptions& options,
                            BModeWorkspace* ws, BModeFrame* out) const {
  const int nl = geo_.num_lines, ns = geo_.num_samples;
  const size_t n = static_cast<size_t>(nl) * ns;
  auto& sec = ws->timings.seconds;
  ws->re.resize(n);
  ws->im.resize(n);
  ws->tmp_re.resize(n);
  ws->tmp_im.resize(n);
  ws->att.resize(n);
  ws->power.resize(options.envelope ? n : static_cast<size_t>(ns));
  ws->speckle_weight.resize(ns);
  // The per-line caches (SpeckleLine), sized for this grid and texture; any change of size
  // forgets every line.
  if (ws->line_owner.size() != static_cast<size_t>(nl) || ws->column_hash.size() != n ||
      ws->texture.size() != n * num_texture_slots_) {
    ws->line_owner.assign(nl, 0);
    ws->line_key.assign(nl, {});
    ws->column_hash.assign(n, 0);
    ws->column_hash_valid.assign(nl, 0);
    ws->texture.assign(n * num_texture_slots_, 0.f);
  }

  const Eigen::Matrix3d R = X_LI.linear();
  const Eigen::Vector3d d = R.col(1);     // scanline direction (y_I, into the tissue)
  const Eigen::Vector3d elev = R.col(2);  // elevation direction (z_I)
  const double top = -0.5 * geo_.pixel_y_m;  // the probe face: top edge of the first row
  const double max_dist = ns * geo_.sample_spacing_m;

  // Slice-profile weights of the four column nodes for each quantised fraction along y_L,
  // normalised to unit energy: w_k = exp(-e_k^2 / 2 sigma^2), e_k = (k - 1 - frac) dy n_y.
  std::vector<std::array<float, 4>> wtable(kWeightBins);
  const double sigma_e = geo_.elevation_fwhm_m * kFwhmToSigma;
  for (int q = 0; q < kWeightBins; ++q) {
    const double frac = (q + 0.5) / kWeightBins;
    double e2 = 0;
    std::array<double, 4> w;
    for (int k = 0; k < 4; ++k) {
      const double e = (k - 1 - frac) * node_dy_ * elev.y();
      w[k] = std::exp(-e * e / (2 * sigma_e * sigma_e));
      e2 += w[k] * w[k];
    }
    for (int k = 0; k < 4; ++k) wtable[q][k] = static_cast<float>(w[k] / std::sqrt(e2));
  }
  // The same, each weight twice (real and imaginary parts of a node): ColumnSum's layout.
  std::vector<float> wtable8(8 * kWeightBins);
  for (int q = 0; q < kWeightBins; ++q)
    for (int k = 0; k < 8; ++k) wtable8[8 * q + k] = wtable[q][k / 2];

  {
    const auto ts = Clock::now();
    scene.PrepareSlice(X_LI);  // counted with the ray casts it serves
    sec[BModeTimings::kRayCast] += Since(ts);
  }
  // Point targets, in the scene's order, by scanline: nearest native sample, slice-profile
  // weight (deposited on their line after its speckle, weighted by its two-way loss there).
  struct PointDeposit {
    int line, sample;
    double amplitude, phase;
  };
  std::vector<PointDeposit> points;
  const Eigen::Isometry3d X_IL = X_LI.inverse();
  for (const PointTarget& pt : scene.PointTargets()) {
    const Eigen::Vector3d p_I = X_IL * pt.p_L;
    const double fi = (p_I.x() + 0.5 * geo_.pixel_x_m) / geo_.line_spacing_m - 0.5;
    const double dist = p_I.y() - top;
    const int i = static_cast<int>(std::lround(fi));
    const int j = static_cast<int>(std::lround(dist / geo_.sample_spacing_m - 0.5));
    if (i < 0 || i >= nl || j < 0 || j >= ns) continue;
    const double e = p_I.z();
    const double w = std::exp(-e * e / (2 * sigma_e * sigma_e));
    points.push_back({i, j, pt.amplitude * point_amp_ * w, two_k_ * ((j + 0.5) * geo_.sample_spacing_m - dist)});
  }

  // The lateral taps of each output line: -hl..hl in that order, those whose source line lies
  // outside the image left out.
  std::vector<float> taps(2 * hl_ + 1);
  std::vector<const float*> src_re(2 * hl_ + 1), src_im(2 * hl_ + 1);
  std::vector<float> lat_re(ns), lat_im(ns);
  const uint64_t noise_salt = Mix64(Mix64(seed_ * 2 + 2) ^ frame_index);
  const float nrms = static_cast<float>(noise_rms_);
  ws->db_lines.create(nl, ns, CV_32FC1);
  // Lateral PSF (tmp -> lat), receiver noise (keyed by seed, frame, sample), TGC, envelope
  // power, log compression: 10 log10(power), of line l.
  auto finish_line = [&](int l) {
    auto t0 = Clock::now();
    int m = 0;
    for (int k = -hl_; k <= hl_; ++k) {
      const int src = l - k;
      if (src < 0 || src >= nl) continue;
      taps[m] = lateral_[k + hl_];
      src_re[m] = ws->tmp_re.data() + static_cast<size_t>(src) * ns;
      src_im[m] = ws->tmp_im.data() + static_cast<size_t>(src) * ns;
      ++m;
    }
    LateralLine(taps.data(), src_re.data(), src_im.data(), m, lat_re.data(), lat_im.data(), ns);
    auto t1 = Clock::now();
    sec[BModeTimings::kPsfLateral] += std::chrono::duration<double>(t1 - t0).count();
    const size_t base = static_cast<size_t>(l) * ns;
    float* power = ws->power.data() + (options.envelope ? base : 0);
    EnvelopeLine(lat_re.data(), lat_im.data(), tgc_.data(), nrms, base, noise_salt, power, ns);
    auto t2 = Clock::now();
    sec[BModeTimings::kEnvelope] += std::chrono::duration<double>(t2 - t1).count();
    PowerToDb(power, ws->db_lines.ptr<float>(l), ns);
    sec[BModeTimings::kCompression] += Since(t2);
  };

  // Per scanline: ray cast, march (attenuation, transmission, interface echoes), speckle,
  // point targets, axial PSF (re, im -> tmp); then the lines whose lateral neighbours are done.
  size_t next_point = 0;
  std::stable_sort(points.begin(), points.end(),
                   [](const PointDeposit& a, const PointDeposit& b) { return a.line < b.line; });
  for (int i = 0; i < nl; ++i) {
    const size_t base = static_cast<size_t>(i) * ns;
    const Eigen::Vector3d o = X_LI * Eigen::Vector3d(geo_.LineX(i), top, 0);
    auto t0 = Clock::now();
    scene.CastRay(o, d, max_dist, &ws->hits);
    auto t1 = Clock::now();
    sec[BModeTimings::kRayCast] += std::chrono::duration<double>(t1 - t0).count();
    std::fill(ws->re.begin() + base, ws->re.begin() + base + ns, 0.f);
    std::fill(ws->im.begin() + base, ws->im.begin() + base + ns, 0.f);
    MarchLine(scene, o, d, i, ws);
    auto t2 = Clock::now();
    sec[BModeTimings::kAttenuation] += std::chrono::duration<double>(t2 - t1).count();
    if (config_.physics.speckle) SpeckleLine(o, d, i, wtable, wtable8, ws);
    auto t3 = Clock::now();
    sec[BModeTimings::kSpeckle] += std::chrono::duration<double>(t3 - t2).count();
    for (; next_point < points.size() && points[next_point].line == i; ++next_point) {
      const PointDeposit& pd = points[next_point];
      const double amp = pd.amplitude * ws->att[base + pd.sample];
      ws->re[base + pd.sample] += static_cast<float>(amp * std::cos(pd.phase));
      ws->im[base + pd.sample] += static_cast<float>(amp * std::sin(pd.phase));
    }
    auto t4 = Clock::now();
    sec[BModeTimings::kAttenuation] += std::chrono::duration<double>(t4 - t3).count();
    AxialLine(axial_re_.data(), axial_im_.data(), ha_, ws->re.data() + base, ws->im.data() + base,
              ws->tmp_re.data() + base, ws->tmp_im.data() + base, ns);
    sec[BModeTimings::kPsfAxial] += Since(t4);
    if (i >= hl_) finish_line(i - hl_);
  }
  for (int l = std::max(0, nl - hl_); l < nl; ++l) finish_line(l);

  // The 8-bit native image (samples x lines), if asked for.
  auto t0 = Clock::now();
  const float lo = static_cast<float>(config_.display_max_db - config_.dynamic_range_db);
  const float scale = static_cast<float>(255.0 / config_.dynamic_range_db);
  const int kx = nl / geo_.out_width, ky = ns / geo_.out_height;
  const bool whole_factors = kx >= 1 && ky >= 1 && kx * geo_.out_width == nl && ky * geo_.out_height == ns;
  if (options.native || !whole_factors) cv::transpose(ws->db_lines, ws->db);
  if (options.native) {
    ws->db.convertTo(out->bmode_native, CV_8UC1, scale, -lo * scale);
  } else {
    out->bmode_native.release();
  }
  sec[BModeTimings::kCompression] += Since(t0);

  // Resample to the output grid (area average in dB; both grids edge to edge). When the native
  // grid is a whole multiple of the output grid, the average of each block of kx lines by ky
  // samples, summed line by line and sample by sample as cv::resize's INTER_AREA sums them,
  // from the line-major image; otherwise cv::resize.
  t0 = Clock::now();
  cv::Mat& db_out = ws->db_out;
  if (whole_factors) {
    // Line-major (output column u, row v), converted to 8 bits, then transposed.
    db_out.create(geo_.out_width, geo_.out_height, CV_32FC1);
    for (int u = 0; u < geo_.out_width; ++u)
      AreaLine(ws->db_lines.ptr<float>(u * kx), static_cast<size_t>(ns), kx, ky, db_out.ptr<float>(u),
               geo_.out_height);
    db_out.convertTo(ws->bmode_lines, CV_8UC1, scale, -lo * scale);
    cv::transpose(ws->bmode_lines, out->bmode);
  } else {
    cv::resize(ws->db, db_out, cv::Size(geo_.out_width, geo_.out_height), 0, 0, cv::INTER_AREA);
    db_out.convertTo(out->bmode, CV_8UC1, scale, -lo * scale);
  }
  sec[BModeTimings::kResample] += Since(t0);

  if (options.envelope) {
    out->envelope.create(ns, nl, CV_32FC1);
    for (int i = 0; i < nl; ++i)
      for (int j = 0; j < ns; ++j)
        out->envelope.at<float>(j, i) = std::sqrt(ws->power[static_cast<size_t>(i) * ns + j]);
  } else {
    out->envelope.release();
  }

  t0 = Clock::now();
  if (options.mask) {
    out->mask = scene.LabelMask(X_LI, geo_.out_width, geo_.out_height, geo_.pixel_x_m, geo_.pixel_y_m);
  } else {
    out->mask.release();
  }
  sec[BModeTimings::kMask] += Since(t0);
  ++ws->timings.frames;
}

}  // namespace bifurc
