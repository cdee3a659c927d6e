#pragma once
/// @file
/// Whole methods from outside (docs/your-method.md): a program run on a recorded sweep folder
/// (docs/recorded-sweep-format.md: the same format a real robot recording has, so a method that
/// works here works on real data) writing predictions.json, or a function the Python module was
/// given returning the same document. Their predictions become the same Bifurcation values
/// BIFURC's pipeline reports (bifurcation.h), so that scoring, the reports, suites and sweeps
/// treat every method alike. The method table (backend, name, keys read, check, how it runs) is
/// declared once here, as the segmentation backends are (pipeline/segmentation/backends.h).
///
/// predictions.json (frame W of the sweep's poses, millimetres):
///
///   {"method": "free text (optional)",
///    "bifurcations": [{"position_mm": [x, y, z], "time_s": 2.4, "confidence": 0.9}, ...],
///    "insertion_point_mm": [x, y, z],
///    "vessel_centres": [{"frame": 12, "u_px": 120.5, "v_px": 80.0, "radius_px": 9.5}, ...]}
///
/// `bifurcations` is required (it may be empty); the first one is the method's choice, the one
/// its insertion point is for (as BIFURC reports its earliest detection first). `time_s` and
/// `confidence` are optional (time: the frame whose image plane passes closest, when absent);
/// `insertion_point_mm` is optional (null or absent: none) and needs a bifurcation;
/// `vessel_centres` are optional per-frame detections in pixels of the frame (frames.csv's frame
/// numbers), shown on the run's page.

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/method/bifurcation.h"
#include "pipeline/method/detection.h"
#include "pipeline/method/method_config.h"
#include "pipeline/method/pipeline.h"

namespace bifurc {

struct MethodInput;

/// A method a caller gives in memory (backend python: the Python module's method=fn).
struct ExternalMethod {
  std::string name;  ///< what result.json calls it (the function's qualified name)
  /// predictions.json's document for the sweep (checked by PredictionsFromJson).
  std::function<nlohmann::json(const MethodInput& input)> run;
};

/// What an outside method is given: a sweep as a recording has it.
struct MethodInput {
  RecordedSweep sweep;           ///< header and frames (poses, times, force_n); file names are set when written
  std::vector<cv::Mat> bmode;    ///< CV_8UC1 B-mode per frame; may be empty (a recording of masks only)
  std::vector<cv::Mat> masks;    ///< the segmentation per frame: CV_8UC1 0/255 or CV_16UC1 labels
  std::vector<cv::Mat> doppler;  ///< CV_32FC1 colour Doppler per frame, or empty
  const ExternalMethod* external = nullptr;   ///< backend python: the caller's function
  const std::atomic<bool>* cancel = nullptr;  ///< backend command: stops the command (CommandCancelled)
};

/// A method's predictions as the pipeline reports them.
struct Predictions {
  std::string method;                       ///< predictions.json's "method" (may be empty)
  std::vector<Bifurcation> bifurcations;    ///< the first: the method's choice, with the insertion point
  std::vector<FrameDetections> centres;     ///< per frame of the sweep; empty when none were given
};

/// How far outside the box of the sweep's image planes a predicted point may lie before it is
/// refused as out of the scene (a unit mistake, metres for millimetres, or another frame): 50 mm,
/// more than the 20-50 mm an insertion point lies cranial of a bifurcation the sweep imaged.
constexpr double kSceneMarginMm = 50;

/// Parses and checks predictions.json text; `name` names it in messages. With `sweep`, positions
/// must lie in its scene (the box of its image planes, widened by kSceneMarginMm), vessel
/// centres in its frames and images; a missing time_s is the time of the frame whose image plane
/// passes closest. Throws InputError naming `name`, the field and the value: malformed JSON, an
/// unknown field, a missing or malformed position, a NaN, a point out of the scene.
Predictions ParsePredictions(const std::string& text, const std::string& name, const RecordedSweep* sweep);

/// The same from a parsed document (a Python function's dict): numbers that are NaN or
/// infinite are refused as the text's would be.
Predictions PredictionsFromJson(const nlohmann::json& document, const std::string& name, const RecordedSweep* sweep);

/// Reads predictions.json (ReadTextFile, then ParsePredictions).
Predictions ReadPredictions(const std::string& path, const RecordedSweep* sweep);

/// predictions.json's document of `predictions` (read back by ParsePredictions to the same values).
nlohmann::json PredictionsJson(const Predictions& predictions, const RecordedSweep* sweep);

/// One entry of the method table.
struct MethodBackend {
  MethodBackendKind kind;
  std::string name;  ///< the `method.backend` value
  std::string doc;
  /// The keys of the `method` section it reads besides `backend`, relative to the section (the
  /// method stage's key reads exactly these while it is the method).
  std::vector<std::string> reads;
  /// Checks before anything is simulated (a command that can run); may be empty.
  std::function<void(const MethodConfig&)> check;
  /// What it reads outside the scenario, for the stage key (the files a command names); may be empty.
  std::function<std::string(const MethodConfig&)> external_inputs;
  /// Its predictions for a sweep; empty for bifurc, which the runner runs through its own stages.
  std::function<Predictions(const MethodConfig&, const MethodInput&)> run;
};

/// Every method, in the order `bifurc keys` lists them.
const std::vector<MethodBackend>& MethodBackends();
const MethodBackend& MethodBackendOf(MethodBackendKind kind);

/// The placeholders of method.command: $IN (the recorded sweep folder) and $OUT (the folder the
/// command writes predictions.json into).
const std::vector<std::string>& MethodCommandPlaceholders();

/// Writes a method's input as a recorded sweep folder: sweep.yaml, frames.csv (with force_n
/// and doppler columns when the sweep has them), images/NNNNN.png, masks/NNNNN.png and
/// doppler/NNNNN.tiff. No ground truth: a method sees what a recording has.
void WriteMethodSweep(const std::string& dir, const MethodInput& input);

/// The predictions as a pipeline result: the bifurcations as BIFURC reports its own, the vessel
/// centres as the frames' detections (lifted to W), no tracks.
PipelineResult PipelineResultOf(const RecordedSweep& sweep, const Predictions& predictions);

/// Runs the configured outside method (not bifurc). Throws InputError naming the command, the
/// file or the field that was wrong; CommandCancelled when input.cancel was set.
Predictions RunOutsideMethod(const MethodConfig& config, const MethodInput& input);

}  // namespace bifurc
