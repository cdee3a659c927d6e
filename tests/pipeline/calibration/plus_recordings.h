#pragma once
// PLUS's own N-wire calibration recordings (tests/data/plus/README.md), read as a PLUS user
// has them: the device set's phantom and registration, the recordings' ProbeToTracker and
// ReferenceToTracker, PLUS's calibration result with its segmented validation points.

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "pipeline/calibration/calibration_validation.h"
#include "pipeline/calibration/n_wire.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/formats/plus_device_set.h"
#include "pipeline/formats/sequence_input.h"

namespace bifurc::test {

/// One of PLUS's test data sets: fCal 1.2 (`fCal_Test_..._3NWires`) or fCal 2.0.
struct PlusDataSet {
  std::string device_set, calibration, validation, result;
};

inline PlusDataSet PlusFcal12() {
  const std::string d = "tests/data/plus/";
  return {d + "PlusDeviceSet_fCal_Sim_SpatialCalibration_1.2.xml", d + "fCal_Test_Calibration_3NWires.igs.mha",
          d + "fCal_Test_Validation_3NWires.igs.mha", d + "FreehandCalibration3NWires.results.xml"};
}

inline PlusDataSet PlusFcal20() {
  const std::string d = "tests/data/plus/";
  return {d + "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml", d + "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha",
          d + "fCal_Test_Validation_3NWires_fCal2.0.igs.mha", d + "FreehandCalibration3NWires_fCal2.0.results.xml"};
}

/// The phantom of a device set in its reference frame.
struct PlusPhantom {
  formats::PlusDeviceSet device_set;
  std::vector<Wire> wires;
  std::vector<NWire> n_wires;
};

inline PlusPhantom ReadPlusPhantom(const std::string& path) {
  PlusPhantom p;
  p.device_set = formats::ReadPlusDeviceSet(path);
  p.wires = WiresInBase(p.device_set.phantom);
  p.n_wires = NWiresOf(p.device_set.phantom, p.wires, path);
  return p;
}

/// A recording read as bifurc calibrate reads it without a prior: ProbeToReference composed
/// from the stored transforms, the device set's approximate spacing.
inline formats::ImportedSweep ReadPlusRecording(const std::string& path, const PlusPhantom& phantom) {
  formats::SequenceInputOptions o;
  o.fixed = &phantom.device_set.coordinate_definitions;
  o.require_calibration = false;
  const double s = phantom.device_set.approximate_spacing_mm;
  o.nominal_spacing_mm = {s, s};
  o.nominal_spacing_source = "ApproximateSpacingMmPerPixel";
  return formats::ReadSequenceSweep(path, o);
}

inline CalibrationRecording RecordingOf(const RecordedSweep& sweep) {
  CalibrationRecording r;
  for (const SweepFrame& f : sweep.frames) {
    r.times_s.push_back(f.time_s);
    r.X_WP.push_back(f.X_WP);
  }
  return r;
}

/// PLUS's segmented points of its validation frames as labelled frames of `sweep` (matched by
/// timestamp; the wire names give the pattern and the slot).
inline std::vector<LabelledNWireFrame> PlusLabelledFrames(const formats::PlusCalibrationReport& report,
                                                          const RecordedSweep& sweep, const PlusPhantom& phantom) {
  std::map<std::string, std::pair<int, int>> slot;  // wire name -> (pattern, 0/1/2)
  for (size_t i = 0; i < phantom.n_wires.size(); ++i) {
    const NWire& n = phantom.n_wires[i];
    slot[phantom.wires[n.side_a].name] = {static_cast<int>(i), 0};
    slot[phantom.wires[n.diagonal].name] = {static_cast<int>(i), 1};
    slot[phantom.wires[n.side_b].name] = {static_cast<int>(i), 2};
  }
  std::vector<LabelledNWireFrame> out;
  for (const auto& f : report.validation_frames) {
    int k = -1;
    for (size_t j = 0; j < sweep.frames.size(); ++j)
      if (std::abs(sweep.frames[j].time_s - f.timestamp_s) < 1e-3) k = static_cast<int>(j);
    if (k < 0 || f.points.size() != 3 * phantom.n_wires.size()) continue;
    LabelledNWireFrame l;
    l.frame_index = k;
    l.patterns.resize(phantom.n_wires.size());
    l.uv_px.resize(phantom.n_wires.size());
    for (size_t i = 0; i < phantom.n_wires.size(); ++i) l.patterns[i] = static_cast<int>(i);
    for (const auto& [name, uv] : f.points) {
      const auto [pattern, q] = slot.at(name);
      l.uv_px[pattern][q] = Eigen::Vector2d(uv[0], uv[1]);
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace bifurc::test
