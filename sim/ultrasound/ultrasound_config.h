#pragma once
/// @file
/// Configuration of the B-mode synthesizer: the scenario's `probe` section (the linear
/// array and the image grid) and `ultrasound` section (tissue parameters, physics switches,
/// display). Data only; derived quantities are in ProbeGeometry (ultrasound_config.cc), the
/// model in bmode_simulator.h. Units are in the field names and converted to SI once, in
/// MakeProbeGeometry. Tissue defaults are from ../shared/facts/ultrasound.md; see
/// docs/ultrasound.md for the model.

#include <array>
#include <cstdint>
#include <string>

#include "pipeline/core/yaml_archive.h"
#include "sim/ultrasound/doppler_config.h"
#include "sim/ultrasound/realism_config.h"

namespace bifurc {

/// The linear array and its image grid (scenario section `probe`).
///
/// Resolution model (pulse-echo, amplitude FWHM): axial = pulse_cycles * lambda / 2, lateral =
/// lambda * f_number, elevation (slice thickness) = lambda * elevation_focus / element_height,
/// with lambda = speed_of_sound / centre frequency. Defaults give 0.308 / 0.462 / 1.54 mm.
struct ProbeConfig {
  int num_scanlines = 256;           ///< scanlines across the aperture (native image columns)
  int samples_per_line = 512;        ///< samples along each scanline (native image rows)
  double aperture_width_mm = 38;     ///< width covered by the scanlines
  double depth_mm = 50;              ///< imaging depth
  double center_frequency_mhz = 5;   ///< transmit centre frequency f0
  double f_number = 1.5;             ///< lateral F-number (lateral FWHM = lambda * F#)
  double pulse_cycles = 2;           ///< cycles of the pulse (axial FWHM = cycles * lambda / 2)
  double element_height_mm = 4;      ///< element height (elevation aperture)
  double elevation_focus_mm = 20;    ///< depth of the elevation lens focus
  double speed_of_sound_m_s = 1540;  ///< speed the scanner assumes (sets lambda and depth axis)
  int image_width_px = 256;          ///< output (segmentation) grid width
  int image_height_px = 256;         ///< output (segmentation) grid height

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("num_scanlines", &num_scanlines, "scanlines across the aperture (native columns)",
             Range::Closed(8, 4096).Because("fewer is no image; arrays have at most a few hundred elements"));
    a->Visit("samples_per_line", &samples_per_line, "samples per scanline (native rows)",
             Range::Closed(16, 16384).Because("4 samples per wavelength over 300 mm at 20 MHz"));
    a->Visit("aperture_width_mm", &aperture_width_mm, "width covered by the scanlines (mm)",
             Range::LeftOpen(0, 200).Because("linear arrays are 2.5-6 cm wide, curved ones up to 10"));
    a->Visit("depth_mm", &depth_mm, "imaging depth (mm)",
             Range::LeftOpen(0, 300).Because("clinical ultrasound images at most about 30 cm deep"));
    a->Visit("center_frequency_mhz", &center_frequency_mhz, "transmit centre frequency (MHz)",
             Range::LeftOpen(0, 50).Because("diagnostic 1-20 MHz, high-frequency probes up to 50"));
    a->Visit("f_number", &f_number, "lateral F-number; lateral FWHM = wavelength * F#",
             Range::LeftOpen(0, 20).Because("receive F-numbers are 0.5-4"));
    a->Visit("pulse_cycles", &pulse_cycles, "pulse length in cycles; axial FWHM = cycles * wavelength / 2",
             Range::LeftOpen(0, 20).Because("imaging pulses are 1-4 cycles"));
    a->Visit("element_height_mm", &element_height_mm, "element height (elevation aperture, mm)",
             Range::LeftOpen(0, 50).Because("elevation apertures are a few mm"));
    a->Visit("elevation_focus_mm", &elevation_focus_mm, "elevation lens focus (mm); slice thickness = wavelength * focus / element height",
             Range::LeftOpen(0, 300).Because("within the 300 mm depth limit"));
    a->Visit("speed_of_sound_m_s", &speed_of_sound_m_s, "speed of sound the scanner assumes (m/s)",
             Range::Closed(1000, 2000).Because("soft tissue 1450-1650 m/s, water 1480; scanners assume 1540"));
    a->Visit("image_width_px", &image_width_px, "output image width (segmentation grid)",
             Range::Closed(1, 4096).Because("the segmentation grid; with the frame count it must fit the memory (scan.length_mm)"));
    a->Visit("image_height_px", &image_height_px, "output image height (segmentation grid)",
             Range::Closed(1, 4096).Because("the segmentation grid; with the frame count it must fit the memory (scan.length_mm)"));
  }
  /// Throws ValidationError when the native grid is coarser than the output grid.
  void Validate() const;
};

/// Acoustic parameters of one tissue.
struct TissueProperties {
  double speed_of_sound_m_s = 1540;     ///< c (documentation and impedance sanity only)
  double attenuation_db_cm_mhz = 0.5;   ///< a: loss a * f * d dB each way
  double impedance_mrayl = 1.63;        ///< Z, for interface reflection R = ((Z2-Z1)/(Z2+Z1))^2
  double scatter_db = 0;                ///< backscatter amplitude relative to muscle speckle
  bool shadows = false;                 ///< blocks the beam fully after its first interface

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("speed_of_sound_m_s", &speed_of_sound_m_s, "speed of sound (m/s)",
             Range::Closed(300, 6000).Because("air 343 m/s to cortical bone 4000, steel 5900"));
    a->Visit("attenuation_db_cm_mhz", &attenuation_db_cm_mhz, "attenuation (dB/cm/MHz, one way)",
             Range::Closed(0, 100).Because("air's 40 dB/cm/MHz is the most attenuating medium here"));
    a->Visit("impedance_mrayl", &impedance_mrayl, "acoustic impedance (MRayl)",
             Range::LeftOpen(0, 100).Because("air 0.0004 MRayl to steel 45"));
    a->Visit("scatter_db", &scatter_db, "speckle amplitude relative to muscle (dB)",
             Range::Closed(-120, 40).Because("dB re muscle: anechoic fluid -80 to the brightest tissue +20"));
    a->Visit("shadows", &shadows,
             "total shadow after entering (air: nothing returns from inside or behind)");
  }
};

/// Parameters of every tissue the scenes name (ultrasound.materials).
struct MaterialsConfig {
  TissueProperties gel{1480, 0.002, 1.48, -80, false};
  TissueProperties water{1480, 0.002, 1.48, -80, false};
  TissueProperties air{343, 40, 0.0004, -80, true};
  TissueProperties skin{1690, 0.35, 1.99, 3, false};
  TissueProperties fat{1455, 0.7, 1.38, -6, false};
  TissueProperties muscle{1580, 1.09, 1.69, 0, false};
  TissueProperties vessel_wall{1580, 1.3, 1.99, 6, false};
  TissueProperties blood{1570, 0.18, 1.61, -50, false};
  TissueProperties bone{3500, 10, 7.0, 0, false};
  TissueProperties plaque{2000, 5, 4.0, 6, false};
  // Gel training phantoms (CAE Blue Phantom-like; docs/ultrasound.md gives the sources).
  TissueProperties phantom_skin{1500, 0.8, 1.55, 6, false};
  TissueProperties phantom_gel{1540, 0.5, 1.62, -4, false};
  TissueProperties phantom_fluid{1570, 0.05, 1.65, -70, false};
  TissueProperties phantom_inclusion{1540, 0.5, 1.70, 12, false};
  // Look-alikes and clutter (ultrasound.realism; docs/ultrasound.md "Realism").
  TissueProperties lymph_node{1540, 0.6, 1.60, -22, false};
  TissueProperties node_hilum{1460, 0.7, 1.40, 6, false};
  TissueProperties nerve{1580, 1.0, 1.66, 10, false};
  TissueProperties fascia{1600, 1.5, 1.75, 10, false};
  // A needle (sim/ultrasound/needle_scene.h; docs/ultrasound.md "The needle in the images").
  TissueProperties steel{5900, 0.05, 45.7, -80, false};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("gel", &gel, "coupling gel");
    a->Visit("water", &water, "water (wire phantoms)");
    a->Visit("air", &air, "air (lost contact)");
    a->Visit("skin", &skin, "skin");
    a->Visit("fat", &fat, "subcutaneous fat");
    a->Visit("muscle", &muscle, "muscle");
    a->Visit("vessel_wall", &vessel_wall, "vessel wall");
    a->Visit("blood", &blood, "blood");
    a->Visit("bone", &bone, "cortical bone");
    a->Visit("plaque", &plaque, "calcified plaque");
    a->Visit("phantom_skin", &phantom_skin, "elastomer skin of a gel phantom");
    a->Visit("phantom_gel", &phantom_gel, "tissue-mimicking matrix of a gel phantom (IEC 61391-1)");
    a->Visit("phantom_fluid", &phantom_fluid, "blood-mimicking fluid of a phantom's vessels (IEC 61685)");
    a->Visit("phantom_inclusion", &phantom_inclusion, "hyperechoic inclusion in a gel phantom");
    a->Visit("lymph_node", &lymph_node, "lymph node cortex (hypoechoic)");
    a->Visit("node_hilum", &node_hilum, "fatty hilum of a lymph node (echogenic)");
    a->Visit("nerve", &nerve, "femoral nerve (fascicles in bright epineurium)");
    a->Visit("fascia", &fascia, "fascia sheet (dense connective tissue)");
    a->Visit("steel", &steel, "stainless steel of a needle's shaft (only in the needle's images)");
  }
};

/// Each physics term can be switched off (for tests and for study).
struct PhysicsSwitches {
  bool attenuation = true;        ///< two-way frequency-dependent attenuation
  bool tgc = true;                ///< time-gain compensation
  bool interface_echoes = true;   ///< specular/diffuse echoes at impedance steps
  bool transmission_loss = true;  ///< (1 - R) at each interface, total shadow in `shadows` tissue
  bool speckle = true;            ///< scatterers fixed in L
  bool elevation = true;          ///< slice thickness: speckle summed across elevation
  bool noise = true;              ///< receiver noise (sets the noise floor)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("attenuation", &attenuation, "two-way attenuation a * f * 2d");
    a->Visit("tgc", &tgc, "time-gain compensation");
    a->Visit("interface_echoes", &interface_echoes, "echoes at impedance steps");
    a->Visit("transmission_loss", &transmission_loss, "transmission loss and shadows");
    a->Visit("speckle", &speckle, "speckle from scatterers fixed in frame L");
    a->Visit("elevation", &elevation, "slice thickness (speckle summed across elevation)");
    a->Visit("noise", &noise, "receiver noise");
  }
};

/// The synthesizer (scenario section `ultrasound`).
struct UltrasoundConfig {
  PhysicsSwitches physics;
  MaterialsConfig materials;
  double tgc_db_per_cm = 10;          ///< TGC gain slope (compensates 2 * a * f of ~1 dB/cm/MHz)
  double gain_db = 0;                 ///< overall gain
  double display_max_db = 10;         ///< envelope level (dB re muscle speckle rms) shown white
  double dynamic_range_db = 60;       ///< display range below display_max_db
  double interface_gain_db = 30;      ///< specular echo of R = 1 relative to muscle speckle rms
  double specular_lobe_deg = 30;      ///< Gaussian specular lobe width (PLUS uses 30 deg)
  double diffuse_fraction = 0.05;     ///< Lambertian part of interface echoes
  double noise_db = -90;              ///< receiver noise rms before TGC (dB re muscle speckle)
  double speckle_cell_mm = 0.1;       ///< in-plane scatterer lattice spacing in L
  double vessel_wall_mm = 0.6;        ///< wall added outside phantom lumens (phantom_scene.h)
  RealismConfig realism;              ///< pulsation, compression, look-alikes, artefacts
  DopplerConfig doppler;              ///< colour-flow Doppler (off by default; doppler.h)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("physics", &physics, "switches of each physics term");
    a->Visit("materials", &materials, "tissue parameters");
    a->Visit("tgc_db_per_cm", &tgc_db_per_cm, "TGC gain slope (dB/cm of depth)",
             Range::Closed(0, 100).Because("scanners compensate a few dB/cm"));
    a->Visit("gain_db", &gain_db, "overall gain (dB)",
             Range::Closed(-100, 100).Because("a scanner's gain knob spans tens of dB"));
    a->Visit("display_max_db", &display_max_db, "envelope level shown white (dB re muscle speckle)",
             Range::Closed(-100, 100).Because("a scanner's gain knob spans tens of dB"));
    a->Visit("dynamic_range_db", &dynamic_range_db, "log-compression dynamic range (dB)",
             Range::LeftOpen(0, 120).Because("scanners display 40-90 dB"));
    a->Visit("interface_gain_db", &interface_gain_db, "specular echo amplitude of a perfect reflector (dB re muscle speckle)",
             Range::Closed(-100, 100).Because("a scanner's gain knob spans tens of dB"));
    a->Visit("specular_lobe_deg", &specular_lobe_deg, "specular lobe sigma (deg)",
             Range::LeftOpen(0, 180).Because("an angle off the normal"));
    a->Visit("diffuse_fraction", &diffuse_fraction, "Lambertian part of interface echoes",
             Range::Closed(0, 1).Because("a fraction"));
    a->Visit("noise_db", &noise_db, "receiver noise rms before TGC (dB re muscle speckle)",
             Range::Closed(-200, 100).Because("dB re muscle: from none to noise above every echo"));
    a->Visit("speckle_cell_mm", &speckle_cell_mm, "in-plane scatterer lattice spacing (mm)",
             Range::Closed(0.01, 10).Because("finer than 0.01 mm is 1/10 of a 15 MHz wavelength and costs 100x; 10 mm is no speckle"));
    a->Visit("vessel_wall_mm", &vessel_wall_mm, "vessel wall thickness added outside each phantom lumen (mm)",
             Range::Closed(0, 5).Because("femoral walls are about 1 mm"));
    a->Visit("realism", &realism, "what real scans show: pulsation, compression, look-alikes, artefacts");
    a->Visit("doppler", &doppler, "colour-flow Doppler: scanner settings and the phantom's blood flow");
  }
};

/// ProbeConfig in SI units plus the derived grid and resolution (metres).
///
/// Grids (image frame I, origin at the centre of the top-left *output* pixel): output pixel
/// (u, v) is at (u * pixel_x_m, v * pixel_y_m). Native sample (i, j) (scanline i, sample j) is
/// at ((i + 0.5) * line_spacing_m - pixel_x_m / 2, (j + 0.5) * sample_spacing_m - pixel_y_m / 2):
/// the native and output grids cover the same area edge to edge (the convention of
/// cv::resize), so area resampling maps one onto the other exactly.
struct ProbeGeometry {
  int num_lines = 0, num_samples = 0, out_width = 0, out_height = 0;
  double line_spacing_m = 0, sample_spacing_m = 0;  ///< native grid
  double pixel_x_m = 0, pixel_y_m = 0;              ///< output grid
  double f0_hz = 0, c_m_s = 0, wavelength_m = 0;
  double axial_fwhm_m = 0, lateral_fwhm_m = 0, elevation_fwhm_m = 0;
  /// x_I of native scanline i (m).
  double LineX(int i) const { return (i + 0.5) * line_spacing_m - 0.5 * pixel_x_m; }
  /// y_I (depth below the probe face) of native sample j (m).
  double SampleY(int j) const { return (j + 0.5) * sample_spacing_m - 0.5 * pixel_y_m; }
};

/// Converts a probe config to SI and derives the grids and resolutions.
ProbeGeometry MakeProbeGeometry(const ProbeConfig& probe);

/// FWHM -> Gaussian sigma.
constexpr double kFwhmToSigma = 0.42466090014400953;  // 1 / (2 sqrt(2 ln 2))

}  // namespace bifurc
