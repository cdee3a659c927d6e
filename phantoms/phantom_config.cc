#include "phantoms/phantom_config.h"

#include <sstream>

namespace bifurc {
void Distribution::Validate() const {
  if (max < min) throw ValidationError("max", "must be >= min (" + ValidationError::ToText(min) + ")", max);
  if (mean < min || mean > max)
    throw ValidationError("mean",
                          "must lie in [min, max] = [" + ValidationError::ToText(min) + ", " +
                              ValidationError::ToText(max) + "]",
                          mean);
}

void PhantomConfig::Validate() const {
  std::ostringstream range;
  range << "[" << insertion_range_mm[0] << ", " << insertion_range_mm[1] << "]";
  if (!(insertion_range_mm[0] < insertion_range_mm[1]))
    throw ValidationError("insertion_range_mm", "the near end must be below the far end",
                          range.str());
  const double reach = geometry.cranial_extent_mm + artery.cfa_length_mm.min;
  if (insertion_range_mm[1] > reach)
    throw ValidationError(
        "insertion_range_mm",
        "the far end must be <= geometry.cranial_extent_mm + artery.cfa_length_mm.min = " +
            ValidationError::ToText(reach) + " mm (the parent artery ends there)",
        range.str());
  if (plaque.enabled && plaque.position_mm.max > 0)
    throw ValidationError("plaque.position_mm.max", "must be <= 0: the plaque sits on the CFA",
                          plaque.position_mm.max);
}

PhantomConfig PresetPhantomConfig(PhantomPreset preset) {
  PhantomConfig c;  // the struct defaults are the human preset
  c.preset = preset;
  switch (preset) {
    case PhantomPreset::kHuman:
      break;
    case PhantomPreset::kPig: {
      // Smaller vessels, packed closer, less regular; the deep branch arises high.
      ArteryConfig& a = c.artery;
      a.cfa_diameter_mm = {4.6, 0.6, 3.5, 6.5};
      // Less round than human vessels and packed closer (the paper: pig vessels
      // "noisy, asymmetric, situated closer together").
      a.aspect_ratio = {0.85, 0.07, 0.7, 1.0};
      a.cfa_depth_mm = {15, 4, 9, 28};
      a.cfa_slope_deg = {3, 4, -6, 12};
      a.cfa_length_mm = {18, 6, 8, 32};
      a.sfa_diameter_ratio = {0.85, 0.06, 0.7, 0.95};
      a.pfa_diameter_ratio = {0.7, 0.08, 0.5, 0.9};
      a.sfa_angle_deg = {6, 4, 0, 18};
      a.pfa_angle_deg = {30, 9, 12, 50};
      a.pfa_azimuth_deg = {35, 25, -10, 90};
      a.pfa_length_mm = {50, 10, 25, 80};
      VeinConfig& v = c.vein;
      v.cfv_width_mm = {7, 1.5, 4.5, 11};
      v.aspect_ratio = {0.55, 0.15, 0.3, 1.0};
      v.medial_offset_mm = {6.0, 1.2, 4.0, 10};
      v.depth_offset_mm = {1.5, 1.5, -2, 5};
      v.sfj_offset_mm = {0, 6, -15, 15};
      v.gsv_depth_mm = {6, 2, 3.5, 10};
      c.tissue.skin_thickness_mm = {1.5, 0.3, 1.0, 2.5};
      c.tissue.fat_thickness_mm = {5, 3, 1.5, 15};
      c.bone.head_diameter_mm = {34, 3, 28, 42};
      c.bone.above_bifurcation_mm = {5, 8, -15, 25};
      c.bone.gap_below_artery_mm = {9, 3, 4, 18};
      c.geometry.tortuosity_mm = {1.2, 0.5, 0.3, 2.5};
      c.geometry.tortuosity_wavelength_mm = 30;
      c.geometry.min_vessel_gap_mm = 0.1;
      break;
    }
    case PhantomPreset::kPhantom: {
      // CAE Blue Phantom-like: large, clean, well separated, elliptical lumens.
      ArteryConfig& a = c.artery;
      a.cfa_diameter_mm = {9, 0.6, 7.5, 10.5};
      a.aspect_ratio = {0.8, 0.05, 0.7, 0.9};
      a.cfa_depth_mm = {22, 3, 15, 30};
      a.cfa_slope_deg = {0, 1, -3, 3};
      a.cfa_length_mm = {45, 6, 32, 60};
      a.sfa_diameter_ratio = {0.9, 0.03, 0.85, 0.95};
      a.pfa_diameter_ratio = {0.8, 0.04, 0.7, 0.9};
      a.sfa_angle_deg = {8, 2, 4, 12};
      a.pfa_angle_deg = {30, 4, 22, 38};
      a.pfa_azimuth_deg = {70, 8, 55, 85};
      a.sfa_azimuth_deg = {250, 10, 230, 270};
      a.pfa_length_mm = {60, 5, 50, 70};
      VeinConfig& v = c.vein;
      v.cfv_width_mm = {11, 1, 9, 13};
      v.aspect_ratio = {0.7, 0.05, 0.6, 0.8};
      v.medial_offset_mm = {18, 1, 16, 21};
      v.depth_offset_mm = {0, 1, -2, 2};
      v.fv_width_ratio = {0.9, 0.03, 0.85, 0.95};
      v.gsv_width_ratio = {0.5, 0.05, 0.4, 0.6};
      v.sfj_offset_mm = {0, 4, -8, 8};
      v.gsv_azimuth_deg = {250, 8, 235, 265};
      v.gsv_depth_mm = {8, 1, 6, 10};
      c.tissue.skin_thickness_mm = Distribution::Fixed(1.5);
      c.tissue.fat_thickness_mm = Distribution::Fixed(8);
      c.tissue.skin_material = "phantom_skin";
      c.tissue.fat_material = "phantom_gel";
      c.tissue.muscle_material = "phantom_gel";
      c.tissue.artery_material = "phantom_fluid";
      c.tissue.vein_material = "phantom_fluid";
      c.bone.enabled = false;
      c.geometry.tortuosity_mm = Distribution::Fixed(0);
      c.geometry.min_vessel_gap_mm = 3;
      break;
    }
  }
  return c;
}

}  // namespace bifurc
