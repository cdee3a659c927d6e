#pragma once
/// @file
/// AcousticScene over the phantoms module: the meshed femoral phantom seen by the
/// B-mode synthesizer. Tissues come from the phantom's material names (the MaterialsConfig
/// names; "calcified_plaque" is plaque). Two things the phantom does not model are added here:
///  - a vessel wall of constant thickness outside every lumen (the phantom meshes lumens only):
///    a scanline crossing a lumen surface at incidence theta passes wall / |cos theta| of wall
///    tissue (at most 3 walls), clipped at the midpoint to a neighbouring crossing;
///  - coupling gel in a layer of `gel_layer_m` above the skin, air above it (where the probe has
///    lost contact: a total shadow).
/// Labels and the label mask are the phantom's own (Phantom::LabelAt, Phantom::LabelMask), so
/// image and mask come from the same triangle surfaces.

#include <unordered_map>

#include "phantoms/phantom.h"
#include "sim/ultrasound/acoustic_scene.h"

namespace bifurc {

struct Lookalikes;
struct FrameDeformation;

/// The phantom as an acoustic scene. Keeps a reference: `phantom` must outlive it.
class PhantomAcousticScene : public AcousticScene {
 public:
  /// @throws InputError if a structure's material is not a known tissue name.
  PhantomAcousticScene(const Phantom& phantom, double wall_m, double gel_layer_m = 1e-3);

  void CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double max_dist_m,
               std::vector<Interface>* out) const override;
  Tissue TissueAt(const Eigen::Vector3d& p_L) const override;
  int LabelAt(const Eigen::Vector3d& p_L) const override { return phantom_.LabelAt(p_L); }
  cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double spacing_x_m,
                    double spacing_y_m) const override {
    return phantom_.LabelMask(X_LI, width, height, spacing_x_m, spacing_y_m);
  }
  void PrepareSlice(const Eigen::Isometry3d& X_LI) const override { phantom_.PrepareSlice(X_LI); }

  /// The queries above with look-alikes and a frame's lumen deformation (realistic_scene.h);
  /// either may be null, and with both null (or nothing deformed) they equal the plain ones.
  void CastRayWith(const Lookalikes* lookalikes, const FrameDeformation* deformation,
                   const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double max_dist_m,
                   std::vector<Interface>* out) const;
  Tissue TissueAtWith(const Lookalikes* lookalikes, const FrameDeformation* deformation,
                      const Eigen::Vector3d& p_L) const;
  int LabelAtWith(const FrameDeformation* deformation, const Eigen::Vector3d& p_L) const;
  cv::Mat LabelMaskWith(const FrameDeformation* deformation, const Eigen::Isometry3d& X_LI, int width,
                        int height, double spacing_x_m, double spacing_y_m) const;

  const Phantom& phantom() const { return phantom_; }
  double wall_m() const { return wall_m_; }

  /// Vessel crossings of the ray after `deformation` (null: the rest mesh), sorted by
  /// distance: rest crossings outside the deformed clusters, plus each deformed cluster's
  /// crossings along the mapped ray, mapped back (realistic_scene.h). `cluster` (if not null)
  /// receives per hit the index of its deformed cluster, -1 for rest hits.
  std::vector<RayHit> VesselHits(const FrameDeformation* deformation, const Eigen::Vector3d& origin_L,
                                 const Eigen::Vector3d& dir_L, double max_dist_m, unsigned targets,
                                 std::vector<int>* cluster = nullptr) const;

 private:
  // Tissue at p ignoring vessels: plaque, bone, look-alike, fascia, layer, gel or air.
  Tissue SurroundingTissueAt(const Eigen::Vector3d& p_L, const Lookalikes* lookalikes = nullptr) const;
  Tissue StructureTissue(int id) const;
  bool NearVessels(const Eigen::Vector3d& p_L) const;

  const Phantom& phantom_;
  double wall_m_, gel_layer_m_;
  std::unordered_map<int, Tissue> tissue_of_structure_;
  Eigen::AlignedBox3d vessel_box_;  ///< vessel bounds grown by the wall (empty: no vessels)
};

/// Tissue of a phantom material name: the MaterialsConfig names plus "calcified_plaque".
/// @throws InputError naming `context` and the name when unknown.
Tissue TissueFromPhantomMaterial(const std::string& material, const std::string& context);

}  // namespace bifurc
