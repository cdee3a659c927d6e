#pragma once
/// @file
/// The scenario file: one YAML document that describes a whole simulated experiment. Each
/// module owns its section's config struct; this aggregate lists them, so that strict loading
/// rejects unknown top-level keys. Key reference: docs/scenario-keys.md (`bifurc keys`).
///
/// Resolution order (CONVENTIONS.md): struct defaults, then the file, then `--set` overrides.
/// Every run writes the resolved scenario next to its outputs (`scenario.resolved.yaml`).

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/method/method_config.h"
#include "pipeline/method/pipeline_config.h"
#include "pipeline/needle/needle_config.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/segmentation/segmentation_config.h"
#include "pipeline/core/yaml_archive.h"
#include "phantoms/phantom.h"
#include "phantoms/phantom_config.h"
#include "sim/calibration/calibration_config.h"
#include "sim/robot/robot_config.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

struct Scenario {
  /// The one seed every random draw of the scenario derives from.
  uint64_t seed = 1;
  PipelineConfig pipeline;
  PhantomConfig phantom;
  RobotConfig robot;    ///< the UR3e, probe, leg and table (sim/robot)
  ScanConfig scan;      ///< the simulated sweep and its faults (sim/robot)
  RenderConfig render;  ///< bifurc render (sim/robot)
  ProbeConfig probe;            ///< the linear array and image grid (sim/ultrasound)
  UltrasoundConfig ultrasound;  ///< the B-mode synthesizer (sim/ultrasound)
  SegmentationConfig segmentation;  ///< frames -> vessel masks (pipeline/segmentation/segmentation.h)
  MethodConfig method;              ///< which method finds the bifurcations (pipeline/method/outside_method.h)
  ScoringConfig scoring;            ///< detections vs ground truth (pipeline/scoring/scoring.h)
  CalibrationSectionConfig calibration;  ///< wire-phantom calibration (sim/calibration)
  NeedleConfig needle;                   ///< the needle sent from BIFURC's site (pipeline/needle)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("seed", &seed, "seed of every random draw in the scenario",
             Range::Closed(0, 9007199254740992).Because(
                 "2^53: exact in a double, so JSON and sweep specs carry it unchanged"));
    a->Visit("pipeline", &pipeline, "BIFURC pipeline parameters");
    a->Visit("phantom", &phantom, "procedural anatomy: vessel trees, tissue, ground truth");
    a->Visit("robot", &robot, "simulated UR3e, probe, leg and table");
    a->Visit("scan", &scan, "simulated robotic sweep and its faults");
    a->Visit("render", &render, "headless rendering of the simulated scan");
    a->Visit("probe", &probe, "linear ultrasound probe and image grid");
    a->Visit("ultrasound", &ultrasound, "B-mode ultrasound synthesizer");
    a->Visit("segmentation", &segmentation, "segmentation backend: frames to vessel masks");
    a->Visit("method", &method, "the method: BIFURC or one from outside (docs/your-method.md)");
    a->Visit("scoring", &scoring, "scoring against the ground truth");
    a->Visit("calibration", &calibration,
             "wire-phantom calibration (bifurc calibrate); the calibration scans declare");
    a->Visit("needle", &needle, "the needle sent from BIFURC's insertion site and its outcome (docs/needle.md)");
  }

  /// Cross-section checks, before anything is simulated: the sweep's frames (scan.length_mm /
  /// scan.speed_mm_s * scan.frame_rate_hz) at most kMaxFrames, and their images
  /// (probe.image_width_px x image_height_px, kBytesPerPixel each) at most kMaxFrameBytes.
  /// Throws ValidationError at scan.length_mm.
  void Validate() const;

  /// A run keeps every frame of its sweep in memory: B-mode (1 byte a pixel), exact labels (2),
  /// the segmentation's mask (1).
  static constexpr double kBytesPerPixel = 4;
  /// The frames' share of memory a run may take: 2 GiB, a tenth of the 24 GB machine the
  /// project runs on, so that two runs in parallel (bifurc suite, sweep) fit with their caches.
  static constexpr double kMaxFrameBytes = 2.0 * 1024 * 1024 * 1024;
  /// Frames of one sweep: 30 000 (1000 s at 30 fps; the paper's sweeps have a few hundred).
  static constexpr double kMaxFrames = 30000;
};

/// Loads a scenario file with `--set` overrides (KEY=VALUE, dotted keys). Every error is an
/// InputError naming file:line:col, the dotted key and the value.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides);

/// Parses scenario text (tests); `name` is used in messages.
Scenario ParseScenario(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides);

/// A scenario from an already parsed file (`root` is not modified: it is cloned before the
/// overrides apply); `name` is used in messages. Sweeps parse a file once and build every
/// configuration from it.
Scenario ScenarioFromYaml(const YAML::Node& root, const std::string& name,
                          const std::vector<std::string>& overrides);

/// The resolved scenario as YAML text (loadable again).
std::string ScenarioToYaml(const Scenario& scenario);

/// The y_L range (m) the scenario's scan can image, for Phantom::Build: the sweep of the
/// transducer-face centre (scan.start_in_L_mm, scan.direction_in_L projected into the skin
/// plane, scan.length_mm), widened by the image's own reach along y_L (half the aperture times
/// the lateral axis's y component; the depth times the sine of the tilt plus the calibration
/// rotation error), by the faults that move the image against the leg (calibration translation,
/// drift over the sweep, periodic amplitude) and by 5 mm for the elevation beam (FWHM about
/// 1.5 mm at 5 MHz) and the controller's tracking error. Conservative: more is meshed than
/// is seen.
MeshExtent ScanMeshExtent(const Scenario& scenario);

}  // namespace bifurc
