#pragma once
/// @file
/// The blood flow of a phantom's vessel trees (docs/ultrasound.md "Colour Doppler"): a
/// FlowField that gives a lumen point of vessel `label` the velocity of its vessel's nearest
/// centreline segment: along the segment's tangent (proximal -> distal) for arteries with the
/// triphasic ArterialVelocity, against it for veins with VenousSpeed, times ProfileFactor of the
/// point's normalised elliptical radius |(u / a_w, v / a_h)| (vessel_tree.h's lumen axes,
/// interpolated along the segment; for arteries divided by the pulsation's diameter factor when
/// the pulsation is on, so the profile fits the pulsating lumen).

#include <cstdint>
#include <vector>

#include "phantoms/scene.h"
#include "sim/ultrasound/flow_model.h"

namespace bifurc {

/// Flow of every vessel of a phantom scene (copied: the scene need not outlive it).
class TreeFlowField : public FlowField {
 public:
  /// `pulsation` sets the cardiac timing; `pulsating_lumen` says whether arterial lumens scale
  /// with ArterialDiameterFactor (ultrasound.realism enabled with its pulsation).
  TreeFlowField(const PhantomScene& scene, const FlowConfig& flow, const PulsationConfig& pulsation,
                bool pulsating_lumen);
  Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p_L, int label, double t_s) const override;

  /// The vessel kind of a label; false if the label is no vessel.
  bool KindOf(int label, VesselKind* kind) const;

 private:
  /// A vessel's centreline segments as columns (structure of arrays, kColumns columns of
  /// `count` doubles each, in segment order), so that VelocityAt evaluates them 2-8 at a time.
  struct VesselFlow {
    VesselKind kind = VesselKind::kArtery;
    size_t count = 0;
    std::vector<double> columns;
    std::vector<Eigen::Vector3d> tangents;  ///< the unit tangent t of each segment
  };
  std::vector<int> index_of_label_;  // label -> index into vessels_, -1 if none
  std::vector<VesselFlow> vessels_;
  FlowConfig flow_;
  PulsationConfig pulsation_;
  bool pulsating_lumen_;
  /// Distinct for every field ever made in the process: VelocityAt's per-thread waveform cache
  /// is keyed by it, not by the address, which a later field may reuse with other settings.
  uint64_t serial_;
};

}  // namespace bifurc
