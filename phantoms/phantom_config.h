#pragma once
/// @file
/// Configuration of a procedural femoral phantom: the anatomical parameters as
/// distributions, the surrounding tissue, meshing resolution and ground-truth settings. Data
/// only; the presets and checks live in phantom_config.cc, the sampling in femoral_scene.h.
///
/// Units: every length is in millimetres and every angle in degrees, as the field names say;
/// they are converted to SI once, when a scene is built. Frame L is described in docs/frames.md.
///
/// Presets: `phantom.preset` (human | pig | phantom) selects the starting values of every other
/// field. When a YAML section is read, the preset key is read first and every other field is
/// reset to that preset's values before the section's own keys apply, so
/// `--set phantom.preset=pig` gives the whole pig anatomy and any further key overrides one
/// value of it. Presets are drawn from ../shared/facts/anatomy.md; rows marked *assumed* there
/// are assumptions here too (see docs/phantoms.md).

#include <array>
#include <string>
#include <type_traits>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// A scalar anatomical parameter drawn per seed: a normal distribution N(mean, sd^2) truncated
/// to [min, max] (redrawn until inside). sd = 0 fixes the value at `mean`.
struct Distribution {
  double mean = 0;
  double sd = 0;
  double min = 0;
  double max = 0;

  /// The range and its reason come from the parameter's own Visit (`a->ParentRange()`):
  /// mean, min and max lie in it, and sd is at most its width (a wider spread would only be
  /// truncated away).
  template <typename Archive>
  void Serialize(Archive* a) {
    const Range r = a->ParentRange();
    const Range spread = r.IsBounded() ? Range::Closed(0, r.hi - r.lo).Because(
                                             "at most the width of the parameter's range")
                                       : Range::AtLeast(0);
    a->Visit("mean", &mean, "mean value (units of the parameter)", r);
    a->Visit("sd", &sd, "standard deviation before truncation; 0 fixes the value", spread);
    a->Visit("min", &min, "lower bound of every draw", r);
    a->Visit("max", &max, "upper bound of every draw", r);
  }
  /// Throws ValidationError unless min <= mean <= max.
  void Validate() const;
  /// A fixed value (sd 0, min = mean = max).
  static Distribution Fixed(double v) { return {v, 0, v, v}; }
};

/// The arterial tree: common femoral artery (CFA) dividing into the superficial femoral (SFA)
/// and profunda femoris (PFA) arteries.
struct ArteryConfig {
  Distribution cfa_diameter_mm{6.5, 1.3, 4.5, 9.5};     ///< CFA lumen width (along x_L)
  Distribution aspect_ratio{1.0, 0.02, 0.9, 1.0};       ///< lumen height / width (1 = round)
  Distribution cfa_depth_mm{20, 6, 10, 38};             ///< CFA centreline depth below skin at y_L = 0
  Distribution cfa_slope_deg{2, 3, -6, 10};             ///< CFA descent, > 0 deeper distally
  Distribution cfa_length_mm{40, 12, 20, 70};           ///< y_L = 0 to the bifurcation along the CFA
  Distribution sfa_diameter_ratio{0.85, 0.05, 0.7, 0.95};  ///< SFA width / CFA width
  Distribution pfa_diameter_ratio{0.75, 0.07, 0.55, 0.9};  ///< PFA width / CFA width
  Distribution sfa_angle_deg{6, 3, 0, 15};              ///< SFA deviation from the CFA axis
  Distribution pfa_angle_deg{26, 7, 12, 45};            ///< PFA deviation from the CFA axis
  Distribution sfa_azimuth_deg{180, 20, 130, 230};      ///< SFA deviation direction (see below)
  Distribution pfa_azimuth_deg{40, 20, 0, 90};          ///< PFA deviation direction (see below)
  Distribution pfa_length_mm{60, 10, 30, 90};           ///< PFA centreline length from the junction

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("cfa_diameter_mm", &cfa_diameter_mm, "CFA lumen width along x_L (mm)",
             Range::Open(0, 30).Because("human CFA 5-10 mm, aneurysmal up to about 20"));
    a->Visit("aspect_ratio", &aspect_ratio, "arterial lumen height / width (1 = round)",
             Range::LeftOpen(0, 2).Because("a lumen flatter than 1:2 either way is not a femoral artery"));
    a->Visit("cfa_depth_mm", &cfa_depth_mm, "CFA centreline depth below the skin at y_L = 0 (mm)",
             Range::LeftOpen(0, 120).Because("1-5 cm in people, up to about 10 in obesity; within the leg"));
    a->Visit("cfa_slope_deg", &cfa_slope_deg, "CFA descent angle, > 0 deeper distally (deg)",
             Range::Open(-45, 45).Because("the CFA runs along the leg, within 45 deg of the skin"));
    a->Visit("cfa_length_mm", &cfa_length_mm, "y_L = 0 (inguinal ligament) to the bifurcation (mm)",
             Range::LeftOpen(0, 150).Because("inguinal ligament to bifurcation 1-8 cm (anatomy.md)"));
    a->Visit("sfa_diameter_ratio", &sfa_diameter_ratio, "SFA width / CFA width (<= 1)",
             Range::LeftOpen(0, 1).Because("a branch is not wider than its parent"));
    a->Visit("pfa_diameter_ratio", &pfa_diameter_ratio, "PFA width / CFA width (<= 1)",
             Range::LeftOpen(0, 1).Because("a branch is not wider than its parent"));
    a->Visit("sfa_angle_deg", &sfa_angle_deg, "SFA deviation from the CFA axis (deg)",
             Range::RightOpen(0, 80).Because("a branch at right angles is not imaged as a Y"));
    a->Visit("pfa_angle_deg", &pfa_angle_deg, "PFA deviation from the CFA axis (deg)",
             Range::Open(0, 80).Because("a branch at right angles is not imaged as a Y"));
    a->Visit("sfa_azimuth_deg", &sfa_azimuth_deg, "direction of the SFA deviation around the CFA axis: 0 deep, 90 lateral, 180 "
             "anterior, 270 medial (deg)",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("pfa_azimuth_deg", &pfa_azimuth_deg, "direction of the PFA deviation around the CFA axis: 0 deep, 90 lateral (deg)",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("pfa_length_mm", &pfa_length_mm, "PFA centreline length from the junction (mm)",
             Range::LeftOpen(0, 300).Because("the PFA is 10-20 cm long"));
  }
};

/// The venous tree: common femoral vein (CFV) medial to the CFA, continuing distally as the
/// femoral vein (FV), joined by the great saphenous vein (GSV) at the saphenofemoral junction.
struct VeinConfig {
  bool enabled = true;
  Distribution cfv_width_mm{12, 2.5, 8, 18};           ///< CFV lumen width (along x_L)
  Distribution aspect_ratio{0.65, 0.1, 0.4, 1.0};      ///< venous lumen height / width
  Distribution medial_offset_mm{10.5, 1.5, 6, 16};     ///< CFV centre medial of the CFA centre
  Distribution depth_offset_mm{2, 1.5, -2, 6};         ///< CFV centre deeper than the CFA centre
  Distribution fv_width_ratio{0.85, 0.05, 0.7, 1.0};   ///< FV width / CFV width
  Distribution gsv_width_ratio{0.4, 0.08, 0.25, 0.6};  ///< GSV width / CFV width
  Distribution sfj_offset_mm{0, 8, -20, 20};           ///< SFJ y_L minus arterial bifurcation y_L
  Distribution gsv_angle_deg{35, 8, 20, 55};           ///< GSV deviation from the CFV axis
  Distribution gsv_azimuth_deg{225, 15, 190, 260};     ///< 180 anterior, 270 medial (deg)
  Distribution gsv_depth_mm{7, 2, 4, 12};              ///< subcutaneous GSV centreline depth

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "include the venous tree");
    a->Visit("cfv_width_mm", &cfv_width_mm, "CFV lumen width along x_L (mm)",
             Range::Open(0, 40).Because("human CFV 8-18 mm, distended up to about 25"));
    a->Visit("aspect_ratio", &aspect_ratio, "venous lumen height / width (veins are flattened)",
             Range::LeftOpen(0, 2).Because("a lumen flatter than 1:2 either way; compression flattens veins further"));
    a->Visit("medial_offset_mm", &medial_offset_mm, "CFV centre medial of the CFA centre (mm)",
             Range::Closed(-60, 60).Because("artery and vein share the femoral sheath, a few cm wide"));
    a->Visit("depth_offset_mm", &depth_offset_mm, "CFV centre deeper than the CFA centre (mm)",
             Range::Closed(-50, 50).Because("artery and vein share the femoral sheath"));
    a->Visit("fv_width_ratio", &fv_width_ratio, "femoral vein width / CFV width (<= 1)",
             Range::LeftOpen(0, 1).Because("a branch is not wider than its parent"));
    a->Visit("gsv_width_ratio", &gsv_width_ratio, "GSV width / CFV width (<= 1)",
             Range::LeftOpen(0, 1).Because("a branch is not wider than its parent"));
    a->Visit("sfj_offset_mm", &sfj_offset_mm, "saphenofemoral junction y_L minus the arterial bifurcation y_L (mm)",
             Range::Closed(-100, 100).Because("the SFJ lies within a few cm of the arterial bifurcation"));
    a->Visit("gsv_angle_deg", &gsv_angle_deg, "GSV deviation from the CFV axis (deg)",
             Range::Open(0, 80).Because("a branch at right angles is not imaged as a Y"));
    a->Visit("gsv_azimuth_deg", &gsv_azimuth_deg, "direction of the GSV deviation: 180 anterior, 270 medial (deg)",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("gsv_depth_mm", &gsv_depth_mm, "depth at which the GSV levels off (mm)",
             Range::LeftOpen(0, 50).Because("the GSV is subcutaneous, in the fat layer"));
  }
};

/// Femoral head (bone) beneath the vessels, a sphere.
struct BoneConfig {
  bool enabled = true;
  Distribution head_diameter_mm{46, 3, 38, 54};
  Distribution above_bifurcation_mm{15, 8, 0, 35};  ///< bifurcation y_L minus head centre y_L
  Distribution gap_below_artery_mm{12, 4, 4, 25};   ///< CFA centre depth to the head's top
  std::string material = "bone";

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "include the femoral head");
    a->Visit("head_diameter_mm", &head_diameter_mm, "femoral head diameter (mm)",
             Range::LeftOpen(0, 80).Because("femoral head 38-54 mm in adults, 28-42 in pigs"));
    a->Visit("above_bifurcation_mm", &above_bifurcation_mm, "how far the head centre lies cranial of the arterial bifurcation (mm)",
             Range::Closed(-150, 150).Because("the head lies in the groin, near the bifurcation"));
    a->Visit("gap_below_artery_mm", &gap_below_artery_mm, "from the CFA centreline down to the top of the head at its centre (mm)",
             Range::Closed(0, 100).Because("the CFA runs over the femoral head, within the leg"));
    a->Visit("material", &material, "material name for the ultrasound synthesizer");
  }
};

/// Optional calcified plaque: a sphere on the outside of an arterial lumen wall (touching it,
/// not cutting into the lumen).
struct PlaqueConfig {
  bool enabled = false;
  Distribution diameter_mm{2, 0.5, 1, 4};
  Distribution position_mm{-30, 8, -50, -5};   ///< along the CFA from the bifurcation (< 0 cranial)
  Distribution azimuth_deg{180, 60, 0, 360};   ///< around the CFA: 0 deep, 90 lateral, 180 anterior
  std::string material = "calcified_plaque";

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "include one calcified plaque on the CFA wall");
    a->Visit("diameter_mm", &diameter_mm, "plaque sphere diameter (mm)",
             Range::LeftOpen(0, 20).Because("calcified nodules are mm to 1 cm"));
    a->Visit("position_mm", &position_mm, "centre along the CFA measured from the bifurcation, < 0 cranial (mm)",
             Range::Closed(-300, 300).Because("on the CFA, within the scene's cranial extent"));
    a->Visit("azimuth_deg", &azimuth_deg, "around the CFA: 0 deep, 90 lateral, 180 anterior (deg)",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("material", &material, "material name for the ultrasound synthesizer");
  }
};

/// Flat tissue layers below the skin plane z_L = 0; muscle fills everything deeper.
struct TissueConfig {
  Distribution skin_thickness_mm{2, 0.3, 1.2, 3};
  Distribution fat_thickness_mm{8, 4, 2, 25};
  std::string skin_material = "skin";
  std::string fat_material = "fat";
  std::string muscle_material = "muscle";
  std::string artery_material = "blood";
  std::string vein_material = "blood";

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("skin_thickness_mm", &skin_thickness_mm, "skin layer thickness (mm)",
             Range::LeftOpen(0, 10).Because("epidermis and dermis are 1-4 mm"));
    a->Visit("fat_thickness_mm", &fat_thickness_mm, "subcutaneous fat thickness (mm)",
             Range::Closed(0, 100).Because("subcutaneous fat is up to about 10 cm in severe obesity"));
    a->Visit("skin_material", &skin_material, "material name of the skin layer");
    a->Visit("fat_material", &fat_material, "material name of the fat layer");
    a->Visit("muscle_material", &muscle_material, "material name below the fat");
    a->Visit("artery_material", &artery_material, "material name of arterial lumens");
    a->Visit("vein_material", &vein_material, "material name of venous lumens");
  }
};

/// Extent of the scene, regularity and the feasibility rules.
struct GeometryConfig {
  double cranial_extent_mm = 60;   ///< vessels start at y_L = -cranial_extent_mm
  double distal_extent_mm = 110;   ///< vessels end at y_L = +distal_extent_mm (PFA earlier)
  Distribution tortuosity_mm{0.5, 0.3, 0, 1.5};  ///< amplitude of a smooth centreline wobble
  double tortuosity_wavelength_mm = 45;
  double junction_blend_mm = 1.0;  ///< smooth-minimum radius at junctions (0 = sharp union)
  double min_vessel_gap_mm = 0.1;  ///< least lumen-to-lumen distance between the trees (walls may touch)
  double min_depth_mm = 1.0;       ///< least depth of any lumen wall below the skin layer
  double imaging_depth_mm = 50;    ///< the bifurcation and insertion range must lie above this

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("cranial_extent_mm", &cranial_extent_mm, "vessels start at y_L = -this (mm)",
             Range::LeftOpen(0, 300).Because("the external iliac above the ligament, inside the pelvis"));
    a->Visit("distal_extent_mm", &distal_extent_mm, "vessels end at y_L = +this (mm)",
             Range::LeftOpen(0, 1000).Because("a leg, groin to ankle, is under 1 m"));
    a->Visit("tortuosity_mm", &tortuosity_mm, "amplitude of a smooth centreline wobble (mm)",
             Range::Closed(0, 10).Because("a wobble wider than a vessel diameter is a loop"));
    a->Visit("tortuosity_wavelength_mm", &tortuosity_wavelength_mm, "wavelength of the wobble along y_L (mm)",
             Range::LeftOpen(5, 1000).Because("shorter is a kink; no longer than a leg"));
    a->Visit("junction_blend_mm", &junction_blend_mm, "smooth-minimum radius that rounds the crotch of each junction (mm)",
             Range::Closed(0, 5).Because("below a branch radius"));
    a->Visit("min_vessel_gap_mm", &min_vessel_gap_mm, "least wall-to-wall distance allowed between the arterial and venous trees (mm)",
             Range::Closed(0, 50).Because("the trees share the femoral sheath, a few cm wide"));
    a->Visit("min_depth_mm", &min_depth_mm, "least depth of any lumen wall below the skin layer (mm)",
             Range::Closed(0, 100).Because("no deeper than the deepest CFA"));
    a->Visit("imaging_depth_mm", &imaging_depth_mm, "the arterial bifurcation and insertion range must lie above this depth (mm)",
             Range::LeftOpen(0, 300).Because("clinical ultrasound images at most about 30 cm deep"));
  }
};

/// Surface meshing resolution (CGAL Surface_mesher criteria).
struct MeshConfig {
  double facet_distance_mm = 0.3;        ///< CGAL's facet distance bound away from the fine zones
  double facet_size_mm = 4;              ///< max radius of surface Delaunay balls there
  double fine_facet_distance_mm = 0.1;   ///< the same where vessels of one tree come close
  double fine_facet_size_mm = 2;
  double fine_gap_mm = 1;                ///< vessels of one tree closer than this are in a fine zone
  double facet_angle_deg = 25;           ///< min facet angle

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("facet_distance_mm", &facet_distance_mm,
             "facet distance bound (mm): the mesh encloses the lumen within about 1.25 x this; imaged lumen "
             "crossings are projected onto the lumen surface whatever the mesh (docs/phantoms.md)",
             Range::Closed(0.001, 1).Because("finer costs hours of meshing; coarser misdraws a 4 mm lumen"));
    a->Visit("facet_size_mm", &facet_size_mm, "largest facet radius (mm)",
             Range::Closed(0.05, 10).Because("finer costs hours of meshing; coarser misdraws a 4 mm lumen"));
    a->Visit("fine_facet_distance_mm", &fine_facet_distance_mm,
             "facet distance bound (mm) in the fine zones: where a vessel comes within fine_gap_mm of another "
             "vessel of its tree (junctions, branches side by side)",
             Range::Closed(0.001, 1).Because("finer costs hours of meshing; coarser misdraws a 4 mm lumen"));
    a->Visit("fine_facet_size_mm", &fine_facet_size_mm, "largest facet radius in the fine zones (mm)",
             Range::Closed(0.05, 10).Because("finer costs hours of meshing; coarser misdraws a 4 mm lumen"));
    a->Visit("fine_gap_mm", &fine_gap_mm,
             "wall-to-wall gap (mm) below which two vessels of one tree are meshed with the fine bounds",
             Range::Closed(0, 50).Because("0: no fine zone beyond the junctions' touching segments; 50 mm covers a whole scene"));
    a->Visit("facet_angle_deg", &facet_angle_deg, "smallest facet angle (deg)",
             Range::Closed(1, 30).Because("CGAL guarantees termination up to 30 deg"));
  }
};

/// Which anatomy a preset describes.
enum class PhantomPreset { kHuman, kPig, kPhantom };
BIFURC_ENUM_NAMES(PhantomPreset, {PhantomPreset::kHuman, "human"}, {PhantomPreset::kPig, "pig"},
                  {PhantomPreset::kPhantom, "phantom"});

struct PhantomConfig;
/// The full configuration of a preset (every field set).
PhantomConfig PresetPhantomConfig(PhantomPreset preset);

/// The `phantom` section of a scenario.
struct PhantomConfig {
  PhantomPreset preset = PhantomPreset::kHuman;
  ArteryConfig artery;
  VeinConfig vein;
  TissueConfig tissue;
  BoneConfig bone;
  PlaqueConfig plaque;
  GeometryConfig geometry;
  MeshConfig mesh;
  /// Insertion range along the parent artery, cranial of the bifurcation (paper: >= 2 cm).
  std::array<double, 2> insertion_range_mm{20, 50};
  double insertion_step_mm = 1.0;  ///< spacing of the insertion-range samples

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("preset", &preset, "human | pig | phantom: starting values of every other key");
    // Reading a section starts from the named preset (see the file comment).
    if constexpr (std::is_same_v<Archive, YamlReader>) ResetToPreset();
    a->Visit("artery", &artery, "arterial tree");
    a->Visit("vein", &vein, "venous tree");
    a->Visit("tissue", &tissue, "tissue layers and lumen materials");
    a->Visit("bone", &bone, "femoral head");
    a->Visit("plaque", &plaque, "optional calcified plaque");
    a->Visit("geometry", &geometry, "scene extent and feasibility rules");
    a->Visit("mesh", &mesh, "surface meshing resolution");
    a->Visit("insertion_range_mm", &insertion_range_mm, "needle-site range cranial of the bifurcation along the parent artery (mm)",
             Range::Closed(0, 500).Because("within cranial_extent_mm + cfa_length_mm"));
    a->Visit("insertion_step_mm", &insertion_step_mm, "sample spacing of the insertion range (mm)",
             Range::LeftOpen(0.01, 100).Because("finer is below the mesh accuracy; coarser skips the range"));
  }
  /// Cross-field checks (ranges inside hard limits, branches not wider than parents, the
  /// insertion range inside the parent artery). Throws ValidationError.
  void Validate() const;

 private:
  void ResetToPreset() {
    const PhantomPreset p = preset;
    *this = PresetPhantomConfig(p);
  }
};

}  // namespace bifurc
