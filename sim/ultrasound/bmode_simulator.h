#pragma once
/// @file
/// Ray-based B-mode synthesizer for a linear array (model and checks in
/// docs/ultrasound.md). For an image-plane pose X_LI it casts one ray per scanline through an
/// AcousticScene, builds the complex reflectivity of every native sample (speckle from
/// scatterers fixed in L summed across the slice thickness, interface echoes, point targets,
/// weighted by two-way attenuation and transmission), convolves it with the separable
/// pulse-echo PSF (axial Gaussian-modulated carrier at f0, lateral Gaussian from the F-number),
/// adds receiver noise, applies TGC, detects the envelope, log-compresses it and resamples the
/// 8-bit image to the output grid. The label mask comes from the scene on the output grid.
///
/// Read-only model (BModeSimulator) and mutable state (BModeWorkspace) are separate: one
/// simulator can render on several threads, one workspace per thread.

#include <Eigen/Geometry>
#include <array>
#include <complex>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/ultrasound/acoustic_scene.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// One simulated frame.
struct BModeFrame {
  cv::Mat bmode;         ///< CV_8UC1, out_height x out_width (the segmentation grid)
  cv::Mat bmode_native;  ///< CV_8UC1, samples_per_line x num_scanlines (only if requested)
  cv::Mat envelope;      ///< CV_32FC1 native, linear envelope after TGC (only if requested)
  cv::Mat mask;          ///< CV_16UC1 on the output grid, the scene's labels (only if requested)
};

/// What Render produces besides the 8-bit images.
struct RenderOptions {
  bool envelope = false;  ///< fill BModeFrame::envelope
  bool mask = true;       ///< fill BModeFrame::mask
  bool native = true;     ///< fill BModeFrame::bmode_native (released otherwise)
};

/// Wall-clock seconds spent in each stage, accumulated over Render calls.
struct BModeTimings {
  enum Stage {
    kRayCast,      ///< scene ray casts (materials along each scanline)
    kAttenuation,  ///< march: attenuation, transmission, interface echo deposits
    kSpeckle,      ///< scatterer field summed across elevation
    kPsfAxial,     ///< axial convolution
    kPsfLateral,   ///< lateral convolution
    kEnvelope,     ///< noise, TGC, envelope
    kCompression,  ///< log compression to 8 bits (native)
    kResample,     ///< native -> output grid
    kMask,         ///< label mask
    kNumStages
  };
  std::array<double, kNumStages> seconds{};
  int frames = 0;
  static const char* Name(int stage);
};

/// Scratch buffers of one rendering thread.
struct BModeWorkspace {
  std::vector<float> re, im, tmp_re, tmp_im;  ///< lines x samples, line-major
  std::vector<float> power;                   ///< |s|^2 after TGC, lines x samples (one line without envelope)
  std::vector<float> att;                     ///< two-way amplitude loss, lines x samples
  std::vector<float> speckle_weight;          ///< speckle weight of each sample of one line
  cv::Mat db_lines;                           ///< native log image (dB), lines x samples
  cv::Mat db;                                 ///< native log image (dB), samples x lines
  cv::Mat db_out;                             ///< output log image (dB)
  cv::Mat bmode_lines;                        ///< output image, lines x rows (before transposing)
  std::vector<Interface> hits;
  /// The runs of one tissue along the scanline being rendered, (first sample, end, tissue), as
  /// BModeSimulator::MarchLine filled them (SpeckleLine reads them).
  std::vector<std::array<int, 3>> tissue_runs;
  /// What a scanline's samples image in x_L, z_L (BModeSimulator::SpeckleLine): per scanline,
  /// the simulator and the exact origin and step in x_L, z_L of its samples. The caches below
  /// depend on x_L, z_L only, and a straight sweep images the same x_L, z_L on every line of
  /// every frame: its frames reuse them while the line's key stays.
  std::vector<uint64_t> line_owner;
  std::vector<std::array<double, 4>> line_key;
  /// Realism texture cache: per scanline, per textured tissue and sample (that order within a
  /// scanline), the texture factor (NaN until computed).
  std::vector<float> texture;
  /// Column hashes of the untilted lines (those read from column_sums below): per scanline and
  /// sample the hash of its (x, z) lattice column, valid where column_hash_valid says so.
  std::vector<uint32_t> column_hash;
  std::vector<uint8_t> column_hash_valid;
  /// Speckle of scanlines whose four column weights are all the same (BModeSimulator::
  /// SpeckleLine: an untilted frame's lines lie at one y_L): the weighted sum of the four
  /// column nodes for every table index, (re, im) interleaved, for the simulator and weights
  /// of the key, so that each sample reads one entry instead of four.
  std::vector<float> column_sums;
  uint64_t column_sums_owner = 0;
  std::array<float, 4> column_sums_key{};
  BModeTimings timings;
};

/// The synthesizer for one probe, tissue table and seed (immutable after construction).
class BModeSimulator {
 public:
  /// Throws InputError for configurations it cannot render (none beyond Validate today).
  BModeSimulator(const ProbeConfig& probe, const UltrasoundConfig& config, uint64_t seed);

  /// Renders the image plane X_LI (pose of image frame I in L; I as in ultrasound_config.h).
  /// `frame_index` keys the receiver noise (same seed, pose and index: same bytes).
  void Render(const AcousticScene& scene, const Eigen::Isometry3d& X_LI, uint64_t frame_index,
              const RenderOptions& options, BModeWorkspace* workspace, BModeFrame* out) const;

  const ProbeGeometry& geometry() const { return geo_; }
  const UltrasoundConfig& config() const { return config_; }
  /// The parameters of one tissue.
  const TissueProperties& Properties(Tissue t) const;

  /// The complex speckle scatterer amplitude of lattice node (ix, iy, iz): a deterministic
  /// function of the seed and the node, E|a|^2 = 1. Node (ix, iy, iz) sits at (ix c, iy dy,
  /// iz c) in L (c = inplane_node_spacing_m, dy = elevation_node_spacing_m); its value is entry
  /// (H(ix, iz) + iy) mod 2^15 of a seeded table of circular complex values.
  std::complex<float> ScattererAt(int32_t ix, int32_t iy, int32_t iz) const;

  /// Spacing (m) of the scatterer lattice along y_L (elevation columns) and in x_L, z_L.
  double elevation_node_spacing_m() const { return node_dy_; }
  double inplane_node_spacing_m() const { return node_c_; }

  /// Backscatter modulation (amplitude factor) of textured tissue t (a Tissue as int) at
  /// (x_L, z_L) (realism texture; structures run along y_L, so the texture is extruded along it).
  float TextureAt(int t, double x_L, double z_L) const;
  /// TextureAt of samples j0 .. j1 - 1 of a line at (x0 + j dx, z0 + j dz) into factor[j]: the
  /// same bits, from loops over samples that vectorise (the synthesizer's fresh lines use it).
  void TextureFactors(int t, double x0, double dx, double z0, double dz, float* factor, int j0, int j1) const;

 private:
  void MarchLine(const AcousticScene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                 int line, BModeWorkspace* ws) const;
  // The needle's comet tail after the far wall of its steel at back_m (chord_m of steel crossed,
  // far-wall echo amp_back, r2 = the far wall's r^2 times its angle factor squared), deposited on
  // the line's re, im.
  void CometTail(double back_m, double chord_m, double amp_back, double r2, float* re, float* im) const;
  void SpeckleLine(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int line,
                   const std::vector<std::array<float, 4>>& wtable, const std::vector<float>& wtable8,
                   BModeWorkspace* ws) const;

  uint32_t ColumnHash(int32_t ix, int32_t iz) const;

  static constexpr uint32_t kTableSize = 1u << 15;
  ProbeConfig probe_;
  UltrasoundConfig config_;
  ProbeGeometry geo_;
  uint64_t seed_;
  double node_c_ = 0, node_dy_ = 0;
  double two_k_ = 0;                          ///< 2 * wavenumber (rad/m)
  std::vector<float> axial_re_, axial_im_;    ///< axial kernel, taps -ha..ha
  std::vector<float> lateral_;                ///< lateral kernel, taps -hl..hl
  int ha_ = 0, hl_ = 0;
  std::array<float, kNumTissues> scatter_amp_{};  ///< speckle amplitude per tissue
  std::array<float, kNumTissues> step_atten_{};   ///< two-way amplitude factor per sample
  std::vector<double> atten_powers_;  ///< per tissue, step_atten_^k for k = 0..num_samples
  std::array<double, kNumTissues> impedance_{};
  std::array<bool, kNumTissues> shadows_{};
  double interface_amp_ = 1, point_amp_ = 1, noise_rms_ = 0;
  std::vector<float> table_;  ///< scatterer table: kTableSize complex entries, (re, im) interleaved, then the first 4 again
  uint32_t seed32_ = 0;
  std::vector<float> tgc_;  ///< per-sample amplitude gain (TGC and overall gain)
  // Realism (ultrasound.realism): which tissues are textured, and the artefact parameters in
  // linear form.
  std::array<bool, kNumTissues> textured_{};
  std::array<bool, kNumTissues> edge_shadowing_{};  ///< entering it from outside can edge-shadow
  double edge_shadow_ = 0;  ///< fraction of transmission a fully grazing crossing loses
  /// sin(edge_shadow_deg): a crossing shadows when |cos(incidence)| is below it, i.e. within
  /// edge_shadow_deg of grazing.
  double edge_shadow_sin_ = 0;
  double reverb_gain_ = 0, reverb_depth_m_ = 0;
  int reverb_bounces_ = 0;
  static constexpr float kTextureDbRange = 40, kTextureStepsPerDb = 32;
  std::vector<float> texture_amp_;  ///< dB -> amplitude table of the texture
  std::array<int, kNumTissues> texture_slot_{};  ///< textured tissue -> 0.., others -1
  int num_texture_slots_ = 0;
  static constexpr int kSteelIndex = static_cast<int>(Tissue::kSteel);
  static constexpr int kMaxTailEchoes = 400;
  double steel_depth_scale_ = 0;    ///< c_probe / c_steel: depth shown per metre of steel crossed
  uint64_t instance_ = 0;  ///< unique per constructed simulator (keys workspace caches)
};

}  // namespace bifurc
