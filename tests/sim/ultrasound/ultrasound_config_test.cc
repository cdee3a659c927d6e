#include "tests/sim/ultrasound/test_util.h"
#include "sim/ultrasound/ultrasound_config.h"

#include <gtest/gtest.h>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {
namespace {

using testing::Load;

TEST(UltrasoundConfig, LoadSaveLoadRoundTrip) {
  const std::string text = R"(
ultrasound:
  physics: {speckle: false, tgc: false}
  materials:
    blood: {attenuation_db_cm_mhz: 0.2, scatter_db: -35}
  dynamic_range_db: 55
  noise_db: -66
)";
  const auto a = Load<UltrasoundConfig>(text, "ultrasound");
  EXPECT_FALSE(a.physics.speckle);
  EXPECT_FALSE(a.physics.tgc);
  EXPECT_TRUE(a.physics.attenuation);
  EXPECT_DOUBLE_EQ(a.materials.blood.attenuation_db_cm_mhz, 0.2);
  EXPECT_DOUBLE_EQ(a.materials.blood.scatter_db, -35);
  EXPECT_DOUBLE_EQ(a.materials.blood.impedance_mrayl, 1.61);  // default kept
  YAML::Node saved;
  saved["ultrasound"] = YamlWriter::Write(a);
  const auto b = Load<UltrasoundConfig>(EmitYaml(saved), "ultrasound");
  EXPECT_EQ(EmitYaml(YamlWriter::Write(a)), EmitYaml(YamlWriter::Write(b)));
  EXPECT_DOUBLE_EQ(b.dynamic_range_db, 55);
  EXPECT_DOUBLE_EQ(b.noise_db, -66);
}

TEST(RealismConfig, LoadSaveLoadRoundTripAndErrorsNameFileKeyAndValue) {
  const std::string text = R"(
ultrasound:
  realism:
    pulsation: {heart_rate_bpm: 90, diameter_change_percent: 10}
    compression: {straight_sweep_force_n: 5, enabled: false}
    lookalikes: {lymph_nodes: 3, femoral_nerve: false}
    artefacts: {edge_shadow: 0, reverberation_bounces: 1}
)";
  const auto a = Load<UltrasoundConfig>(text, "ultrasound");
  EXPECT_EQ(a.realism.pulsation.heart_rate_bpm, 90);
  EXPECT_FALSE(a.realism.compression.enabled);
  EXPECT_EQ(a.realism.lookalikes.lymph_nodes, 3);
  EXPECT_EQ(a.realism.artefacts.edge_shadow, 0);
  EXPECT_TRUE(a.realism.enabled);
  EXPECT_EQ(EmitYaml(YamlWriter::Write(a)), testing::UltrasoundRoundTripYaml(a));
  auto message = testing::UltrasoundLoadError;
  EXPECT_EQ(message("ultrasound:\n  realism:\n    pulsation: {heart_rate_bpm: 500}\n"),
            "t.yaml:3:33: ultrasound.realism.pulsation.heart_rate_bpm: must be in [20, 240] (got 500)");
  EXPECT_EQ(message("ultrasound:\n  realism:\n    artefacts: {edge_shadow: 1.5}\n"),
            "t.yaml:3:30: ultrasound.realism.artefacts.edge_shadow: must be in [0, 1] (got 1.5)");
}

TEST(ProbeConfig, LoadSaveLoadRoundTrip) {
  const auto a = Load<ProbeConfig>("probe: {num_scanlines: 300, f_number: 2, depth_mm: 40}\n", "probe");
  EXPECT_EQ(a.num_scanlines, 300);
  YAML::Node saved;
  saved["probe"] = YamlWriter::Write(a);
  const auto b = Load<ProbeConfig>(EmitYaml(saved), "probe");
  EXPECT_EQ(EmitYaml(YamlWriter::Write(a)), EmitYaml(YamlWriter::Write(b)));
  EXPECT_DOUBLE_EQ(b.f_number, 2);
  EXPECT_DOUBLE_EQ(b.depth_mm, 40);
}

TEST(ProbeConfig, ErrorsNameFileKeyAndValue) {
  auto message = [](const std::string& text) {
    try {
      Load<ProbeConfig>(text, "probe");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("probe:\n  samples_per_line: 100\n"),
            "t.yaml:2:21: probe.samples_per_line: must be >= image_height_px (256) (got 100)");
  EXPECT_EQ(message("probe:\n  f_number: -1\n"), "t.yaml:2:13: probe.f_number: must be in (0, 20] (got -1)");
  EXPECT_EQ(message("probe:\n  fnumber: 2\n"),
            "t.yaml:2:3: probe.fnumber: unknown key (known keys here: num_scanlines, samples_per_line, "
            "aperture_width_mm, depth_mm, center_frequency_mhz, f_number, pulse_cycles, element_height_mm, "
            "elevation_focus_mm, speed_of_sound_m_s, image_width_px, image_height_px)");
}

TEST(ProbeGeometry, ResolutionFromTheTextbookFormulas) {
  ProbeConfig p;  // 5 MHz, c 1540: lambda 0.308 mm
  const ProbeGeometry g = MakeProbeGeometry(p);
  EXPECT_NEAR(g.wavelength_m, 0.308e-3, 1e-9);
  EXPECT_NEAR(g.axial_fwhm_m, 2 * 0.308e-3 / 2, 1e-9);      // 2 cycles
  EXPECT_NEAR(g.lateral_fwhm_m, 1.5 * 0.308e-3, 1e-9);      // F# 1.5
  EXPECT_NEAR(g.elevation_fwhm_m, 0.308e-3 * 20 / 4, 1e-9);  // focus 20 mm, element 4 mm
  EXPECT_NEAR(g.pixel_x_m, 38e-3 / 256, 1e-12);
  EXPECT_NEAR(g.pixel_y_m, 50e-3 / 256, 1e-12);
  // Native and output grids are edge to edge: two native samples average to one pixel centre.
  EXPECT_NEAR(0.5 * (g.SampleY(6) + g.SampleY(7)), 3 * g.pixel_y_m, 1e-12);
  EXPECT_NEAR(g.LineX(5), 5 * g.pixel_x_m, 1e-12);
}

}  // namespace
}  // namespace bifurc
