#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

void ProbeConfig::Validate() const {
  if (num_scanlines < image_width_px)
    throw ValidationError("num_scanlines", "must be >= image_width_px (" + std::to_string(image_width_px) + ")",
                          num_scanlines);
  if (samples_per_line < image_height_px)
    throw ValidationError("samples_per_line",
                          "must be >= image_height_px (" + std::to_string(image_height_px) + ")",
                          samples_per_line);
}

ProbeGeometry MakeProbeGeometry(const ProbeConfig& p) {
  ProbeGeometry g;
  g.num_lines = p.num_scanlines;
  g.num_samples = p.samples_per_line;
  g.out_width = p.image_width_px;
  g.out_height = p.image_height_px;
  const double width = p.aperture_width_mm * 1e-3, depth = p.depth_mm * 1e-3;
  g.line_spacing_m = width / p.num_scanlines;
  g.sample_spacing_m = depth / p.samples_per_line;
  g.pixel_x_m = width / p.image_width_px;
  g.pixel_y_m = depth / p.image_height_px;
  g.f0_hz = p.center_frequency_mhz * 1e6;
  g.c_m_s = p.speed_of_sound_m_s;
  g.wavelength_m = g.c_m_s / g.f0_hz;
  g.axial_fwhm_m = p.pulse_cycles * g.wavelength_m / 2;
  g.lateral_fwhm_m = g.wavelength_m * p.f_number;
  g.elevation_fwhm_m = g.wavelength_m * p.elevation_focus_mm / p.element_height_mm;
  return g;
}

}  // namespace bifurc
