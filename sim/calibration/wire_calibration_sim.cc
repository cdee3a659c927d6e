#include "sim/calibration/wire_calibration_sim.h"

#include <chrono>
#include <cstdio>

#include "pipeline/core/check.h"
#include "sim/calibration/calibration_scan.h"
#include "sim/robot/scan_scene.h"
#include "sim/ultrasound/bmode_simulator.h"

namespace bifurc {

namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string FrameName(int k, const char* dir) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%s/%05d.png", dir, k);
  return buf;
}
}  // namespace

ScanImageConfig ImageGridOf(const ProbeConfig& probe) {
  ScanImageConfig image;
  image.width_px = probe.image_width_px;
  image.height_px = probe.image_height_px;
  image.width_mm = probe.aperture_width_mm;
  image.depth_mm = probe.depth_mm;
  return image;
}

TrueCalibration TrueCalibrationOf(const RobotConfig& robot, const ScanConfig& scan,
                                  const ProbeConfig& probe) {
  TrueCalibration t;
  t.X_PI_assumed = NominalImageInProbe(robot.probe, ImageGridOf(probe));
  CalibrationVector delta = CalibrationVector::Zero();
  const auto& f = scan.faults;
  delta.head<6>() << f.calibration_translation_mm[0], f.calibration_translation_mm[1],
      f.calibration_translation_mm[2], f.calibration_rotation_deg[0], f.calibration_rotation_deg[1],
      f.calibration_rotation_deg[2];
  t.X_PI = ApplyCalibrationDelta(t.X_PI_assumed, delta);
  t.pose_time_offset_s = -f.pose_delay_ms * 1e-3;
  return t;
}

WireCalibrationSim SimulateWireCalibration(const RobotConfig& robot, const ScanConfig& scan,
                                           const ProbeConfig& probe,
                                           const UltrasoundConfig& ultrasound,
                                           const CalibrationSectionConfig& calibration,
                                           uint64_t seed, const std::string& where,
                                           const WireFrameSink& sink) {
  WireCalibrationSim out;
  // The robot's calibration scan.
  auto t0 = Clock::now();
  ScanOptions options;
  options.image = ImageGridOf(probe);
  out.scan = SimulateCalibrationScan(robot, calibration, scan, seed, options);
  out.simulate_s = Since(t0);
  out.wires = MakeWiresFile(calibration.phantom);
  const std::vector<Wire> wires_T = WiresInTank(out.wires);
  out.sweep = ToRecordedSweep(out.scan, "");

  // Images of every kept frame at its true pose, and their echoes.
  UltrasoundConfig tank = ultrasound;
  tank.tgc_db_per_cm = calibration.phantom.tgc_db_per_cm;
  const BModeSimulator sim(probe, tank, seed);
  const ProbeGeometry& g = sim.geometry();
  BModeWorkspace ws;
  BModeFrame frame;
  RenderOptions render;
  render.mask = false;
  size_t kept = 0;
  for (const ScanFrame& f : out.scan.frames) {
    if (f.dropped) continue;
    auto t1 = Clock::now();
    const Eigen::Isometry3d X_TI = f.X_WL_true.inverse() * f.X_WI_true;
    const AnalyticScene scene = WireSceneForPlane(wires_T, X_TI, calibration.phantom, g);
    sim.Render(scene, X_TI, static_cast<uint64_t>(f.frame), render, &ws, &frame);
    out.truth.push_back(WireCrossingsInImage(wires_T, X_TI, g));
    const cv::Mat mask = WireLabelMask(out.truth.back(), calibration.phantom, g);
    SweepFrame& row = out.sweep.frames[kept];
    BIFURC_CHECK(row.frame == f.frame);
    row.image = FrameName(f.frame, "images");
    row.mask = FrameName(f.frame, "masks");
    out.render_s += Since(t1);
    auto t2 = Clock::now();
    out.echoes.push_back(DetectWireEchoes(frame.bmode, out.sweep.header.pixel_spacing_mm,
                                          calibration.estimator.detection));
    out.detect_s += Since(t2);
    if (sink) sink(kept, row, frame.bmode, mask);
    ++kept;
  }
  BIFURC_CHECK(kept == out.sweep.frames.size());

  // The solve, from what a real calibration has: reported poses, the assumed X_PI, echoes.
  out.result =
      SolveWireCalibration(WireCalibrationInput::FromSweep(out.sweep), WiresInBase(out.wires),
                           out.echoes, calibration.estimator.solver, where);
  return out;
}

}  // namespace bifurc
