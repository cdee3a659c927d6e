#pragma once
/// @file
/// What real femoral scans show that the clean synthesizer does not: the scenario's
/// `ultrasound.realism` section. Data only; the closed forms are in realism.h, the anatomy
/// (look-alikes, per-frame lumen deformation) in realistic_scene.h, the image effects in
/// bmode_simulator.cc. Every effect has its own switch and `enabled` switches them all; model,
/// numbers and sources: docs/ultrasound.md ("Realism").

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// Arterial pulsation: every arterial lumen scales about its centre by
/// 1 + (diameter_change_percent / 100) * w(phase), w a raised-cosine systolic pulse in [0, 1].
struct PulsationConfig {
  bool enabled = true;
  double heart_rate_bpm = 70;             ///< cardiac cycle 60 / heart_rate_bpm seconds
  double diameter_change_percent = 6;     ///< peak systolic diameter increase over diastole
  double systole_fraction = 0.35;         ///< part of the cycle the pulse lasts (rest: diastole)
  double phase_at_start = 0;              ///< cycle phase (0..1) of the first frame

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "arterial lumens follow a cardiac waveform");
    a->Visit("heart_rate_bpm", &heart_rate_bpm, "heart rate (beats per minute)",
             Range::Closed(20, 240).Because("resting bradycardia to maximal tachycardia"));
    a->Visit("diameter_change_percent", &diameter_change_percent, "systolic arterial diameter increase over diastole (%)",
             Range::Closed(0, 30).Because("femoral diameter changes 5-10% over a beat"));
    a->Visit("systole_fraction", &systole_fraction, "fraction of the cycle the systolic pulse lasts",
             Range::LeftOpen(0, 1).Because("a fraction of the cycle"));
    a->Visit("phase_at_start", &phase_at_start, "cycle phase of the first frame (0..1)",
             Range::RightOpen(0, 1).Because("a phase of the cycle"));
  }
};

/// Vein compression under the probe: the contact force over the probe face is a uniform strip
/// load; the vertical stress it causes at a vein's depth (Flamant/Boussinesq strip load) minus
/// the venous pressure is the collapsing transmural pressure; lumen height falls linearly with
/// it and the lumen closes below `closed_height_fraction`.
struct CompressionConfig {
  bool enabled = true;
  double straight_sweep_force_n = 2;    ///< contact force of a straight sweep (robot: MuJoCo)
  /// Compression manoeuvre of a straight sweep (the paper's "pressure sensing"): the
  /// force swings between straight_sweep_force_n and straight_sweep_force_n + this (N), so veins
  /// flatten and recover while arteries keep their section. 0: a constant force.
  double force_modulation_n = 0;
  double force_modulation_period_s = 1;  ///< period of the swing (s)
  double footprint_mm = 10;             ///< probe face extent along the leg (elevation)
  double venous_pressure_mmhg = 10;     ///< intraluminal pressure of the femoral veins, supine
  double collapse_pressure_mmhg = 30;   ///< transmural pressure that flattens a vein fully
  double closed_height_fraction = 0.15; ///< height / rest height below which the lumen is closed
  double widening = 0.3;                ///< width gain per unit of height lost (d(w/w0) / d(1 - h/h0))

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "veins flatten under the probe's contact pressure");
    a->Visit("straight_sweep_force_n", &straight_sweep_force_n, "probe contact force of a straight sweep (N); robot poses use MuJoCo's contact force",
             Range::Closed(0, 50).Because("sweeps press 1-20 N; the UR3e carries 30 N"));
    a->Visit("force_modulation_n", &force_modulation_n, "straight sweep: extra force at the peak of a compression swing (N); 0 keeps the force constant",
             Range::Closed(0, 50).Because("sweeps press 1-20 N; the UR3e carries 30 N"));
    a->Visit("force_modulation_period_s", &force_modulation_period_s, "straight sweep: period of the compression swing (s)",
             Range::Closed(0.1, 60).Because("a press-release takes a fraction of a second to seconds"));
    a->Visit("footprint_mm", &footprint_mm, "probe face extent along the leg (elevation, mm)",
             Range::LeftOpen(0, 100).Because("a probe face is 1-2 cm thick"));
    a->Visit("venous_pressure_mmhg", &venous_pressure_mmhg, "femoral venous pressure, supine (mmHg)",
             Range::Closed(0, 100).Because("supine femoral venous pressure is 5-15 mmHg"));
    a->Visit("collapse_pressure_mmhg", &collapse_pressure_mmhg, "collapsing transmural pressure that flattens a vein to zero height (mmHg)",
             Range::LeftOpen(0, 300).Because("above systolic pressure everything collapses"));
    a->Visit("closed_height_fraction", &closed_height_fraction, "height / rest height below which a vein is closed (absent from image and mask)",
             Range::Closed(0, 1).Because("a fraction of the rest height"));
    a->Visit("widening", &widening, "vein width gain per unit of relative height lost",
             Range::Closed(0, 1).Because("a compressed vein keeps its perimeter: at most as much wider as it is lower"));
  }
};

/// Structures that look like vessels or clutter the image (placed per anatomy, seeded).
struct LookalikesConfig {
  int lymph_nodes = 2;                 ///< inguinal lymph nodes in the subcutaneous fat
  double node_short_axis_mm = 5;       ///< node depth (short axis) extent
  double node_long_axis_mm = 12;       ///< node extent along the leg
  bool femoral_nerve = true;           ///< bright honeycomb band lateral to the artery
  double nerve_width_mm = 8;           ///< lateral extent of the femoral nerve
  double nerve_thickness_mm = 3;       ///< depth extent of the femoral nerve
  bool fascia = true;                  ///< fascia lata (fat/muscle) and one intermuscular fascia
  double fascia_thickness_mm = 0.4;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("lymph_nodes", &lymph_nodes, "inguinal lymph nodes (hypoechoic ovals, bright hilum)",
             Range::Closed(0, 8).Because("the superficial inguinal group has 8-10 nodes, few in one sweep"));
    a->Visit("node_short_axis_mm", &node_short_axis_mm, "lymph node short axis (depth, mm)",
             Range::Closed(1, 15).Because("inguinal nodes are normal below 10-15 mm short axis"));
    a->Visit("node_long_axis_mm", &node_long_axis_mm, "lymph node long axis (along the leg, mm)",
             Range::Closed(1, 40).Because("inguinal nodes are up to about 3 cm long"));
    a->Visit("femoral_nerve", &femoral_nerve, "femoral nerve lateral to the artery");
    a->Visit("nerve_width_mm", &nerve_width_mm, "femoral nerve width (mm)",
             Range::Closed(1, 20).Because("the femoral nerve is about 1 cm wide"));
    a->Visit("nerve_thickness_mm", &nerve_thickness_mm, "femoral nerve thickness (mm)",
             Range::Closed(0.5, 10).Because("the femoral nerve is a few mm thick"));
    a->Visit("fascia", &fascia, "bright fascia sheets (fascia lata, intermuscular)");
    a->Visit("fascia_thickness_mm", &fascia_thickness_mm, "fascia sheet thickness (mm)",
             Range::Closed(0.05, 3).Because("fascia lata is under 1-2 mm"));
  }
};

/// Tissue texture and imaging artefacts (bmode_simulator.cc).
struct ArtefactsConfig {
  double muscle_fibre_db = 4;        ///< rms of the streaky muscle texture (0: off)
  double fat_lobule_mm = 3;          ///< fat lobule size (cellular texture)
  double fat_septa_db = 8;           ///< brightness of the septa between fat lobules (0: off)
  double nerve_fascicle_mm = 0.9;    ///< fascicle size of the honeycomb nerve texture
  double wall_echo_db = 6;           ///< extra intima-media (vessel wall) backscatter
  double reverberation_db = -18;     ///< per-bounce level of reverberation copies below the skin
  double reverberation_depth_mm = 6; ///< interfaces shallower than this reverberate
  int reverberation_bounces = 2;     ///< copies per interface (0: off)
  double lumen_haze_db = -38;        ///< clutter haze backscatter in blood (re muscle speckle)
  double edge_shadow = 0.8;          ///< transmission lost by a ray grazing a vessel wall (0: off)
  double edge_shadow_deg = 30;       ///< angular half-width of the grazing band (from 90 deg)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("muscle_fibre_db", &muscle_fibre_db, "rms of the streaky muscle fibre texture (dB)",
             Range::Closed(0, 20).Because("texture contrast seen in B-mode, a few dB"));
    a->Visit("fat_lobule_mm", &fat_lobule_mm, "fat lobule size (mm)",
             Range::Closed(0.5, 20).Because("fat lobules are mm to 2 cm"));
    a->Visit("fat_septa_db", &fat_septa_db, "brightness of the septa between fat lobules (dB)",
             Range::Closed(0, 30).Because("texture contrast seen in B-mode"));
    a->Visit("nerve_fascicle_mm", &nerve_fascicle_mm, "fascicle size of the nerve honeycomb (mm)",
             Range::Closed(0.2, 5).Because("fascicles are about 1 mm"));
    a->Visit("wall_echo_db", &wall_echo_db, "extra backscatter of the vessel wall (intima-media, dB)",
             Range::Closed(0, 30).Because("texture contrast seen in B-mode"));
    a->Visit("reverberation_db", &reverberation_db, "level of each reverberation bounce relative to its source echo (dB)",
             Range::Closed(-80, 0).Because("a bounce is weaker than its source echo"));
    a->Visit("reverberation_depth_mm", &reverberation_depth_mm, "interfaces shallower than this reverberate (mm)",
             Range::Closed(0, 300).Because("within the 300 mm depth limit"));
    a->Visit("reverberation_bounces", &reverberation_bounces, "reverberation copies per interface",
             Range::Closed(0, 5).Because("each bounce loses tens of dB"));
    a->Visit("lumen_haze_db", &lumen_haze_db, "clutter haze backscatter in blood (dB re muscle)",
             Range::Closed(-80, 0).Because("haze is darker than muscle"));
    a->Visit("edge_shadow", &edge_shadow, "fraction of transmission lost by a ray grazing a vessel wall (refraction shadow)",
             Range::Closed(0, 1).Because("a fraction"));
    a->Visit("edge_shadow_deg", &edge_shadow_deg, "half-width of the grazing-incidence band that shadows (deg from 90)",
             Range::LeftOpen(0, 90).Because("an angle off grazing"));
  }
};

/// The `ultrasound.realism` section.
struct RealismConfig {
  bool enabled = true;  ///< false: every effect below off (the clean synthesizer)
  PulsationConfig pulsation;
  CompressionConfig compression;
  LookalikesConfig lookalikes;
  ArtefactsConfig artefacts;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "every realism effect (false: the clean synthesizer)");
    a->Visit("pulsation", &pulsation, "arterial pulsation");
    a->Visit("compression", &compression, "vein compression under the probe");
    a->Visit("lookalikes", &lookalikes, "lymph nodes, femoral nerve, fascia");
    a->Visit("artefacts", &artefacts, "tissue texture and imaging artefacts");
  }
};

}  // namespace bifurc
