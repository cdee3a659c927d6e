#pragma once
/// @file
/// What the B-mode synthesizer needs to know about the anatomy: an abstract acoustic scene in
/// the phantom frame L (origin on the skin, y_L proximal -> distal, z_L out of the skin). The
/// analytic scenes (analytic_scene.h) implement it for the physics tests; PhantomAcousticScene
/// (phantom_scene.h) adapts the phantoms module.

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace bifurc {

/// The tissues the synthesizer knows (parameters in MaterialsConfig).
enum class Tissue : uint8_t {
  kGel,
  kWater,
  kAir,
  kSkin,
  kFat,
  kMuscle,
  kVesselWall,
  kBlood,
  kBone,
  kPlaque,
  kPhantomSkin,       ///< elastomer skin of a gel training phantom
  kPhantomGel,        ///< tissue-mimicking matrix of a gel phantom
  kPhantomFluid,      ///< blood-mimicking fluid in a phantom's vessels
  kPhantomInclusion,  ///< hyperechoic inclusion (target) in a gel phantom
  kLymphNode,         ///< lymph node cortex (a look-alike: ultrasound.realism.lookalikes)
  kNodeHilum,         ///< fatty hilum of a lymph node
  kNerve,             ///< femoral nerve
  kFascia,            ///< fascia sheet
  kSteel,             ///< a needle's stainless steel shaft (sim/ultrasound/needle_scene.h)
};
constexpr int kNumTissues = 19;

/// The YAML/material name of a tissue ("vessel_wall", ...).
const char* TissueName(Tissue t);
/// Tissue from a material name (the names of MaterialsConfig); throws InputError naming
/// `context` and the name when unknown.
Tissue TissueFromName(const std::string& name, const std::string& context);

/// One surface crossing along a ray.
struct Interface {
  double distance_m = 0;                      ///< along the (unit) ray direction
  Eigen::Vector3d normal_L = Eigen::Vector3d::UnitZ();  ///< unit surface normal (either sign)
  Tissue before = Tissue::kGel;               ///< tissue on the near side
  Tissue after = Tissue::kGel;                ///< tissue on the far side
};

/// An ideal point reflector (a wire seen end-on, a calibration bead).
struct PointTarget {
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();
  double amplitude = 1;  ///< echo amplitude relative to a perfect specular reflector
};

/// Read-only acoustic description of the anatomy in frame L. Implementations must be safe to
/// query from several threads at once.
class AcousticScene {
 public:
  virtual ~AcousticScene() = default;

  /// Every tissue change along the ray origin_L + t dir_L, 0 < t <= max_dist_m, sorted by t.
  /// `dir_L` is a unit vector. `out` is cleared first. Hits where the tissue does not change
  /// may be omitted.
  virtual void CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L,
                       double max_dist_m, std::vector<Interface>* out) const = 0;

  /// Tissue at a point.
  virtual Tissue TissueAt(const Eigen::Vector3d& p_L) const = 0;

  /// Ground-truth label at a point (0 background; the phantom's ids).
  virtual int LabelAt(const Eigen::Vector3d& p_L) const = 0;

  /// The exact label mask of the image plane: pixel (u, v) is the point X_LI * (u sx, v sy, 0).
  /// CV_16UC1, height x width. The default samples LabelAt at every pixel centre.
  virtual cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width, int height,
                            double spacing_x_m, double spacing_y_m) const;

  /// A hint for speed, never for results: the calling thread's next CastRay calls are the
  /// scanlines of the image plane of X_LI (in z_I = 0, along y_I). The default does nothing;
  /// the phantom scene indexes the mesh triangles crossing that plane (Phantom::PrepareSlice).
  virtual void PrepareSlice(const Eigen::Isometry3d& X_LI) const { (void)X_LI; }

  /// Point reflectors (default none).
  virtual const std::vector<PointTarget>& PointTargets() const;
};

}  // namespace bifurc
