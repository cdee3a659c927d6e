#include "pipeline/formats/plus_device_set.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "pipeline/calibration/n_wire.h"
#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/formats/containers.h"

namespace bifurc::formats {

namespace {

// "PATH:LINE: Element Attribute" for messages.
std::string At(const std::string& path, const XmlElement& e, const std::string& what = "") {
  return path + ":" + std::to_string(e.line) + ": " + e.name + (what.empty() ? "" : " " + what);
}

const std::string& Required(const XmlElement& e, const std::string& key, const std::string& path) {
  const std::string* v = e.Attribute(key);
  if (!v) throw InputError(At(path, e) + ": " + key + ": missing");
  return *v;
}

// A list of finite numbers; `count` of them (0: any number of at least one).
std::vector<double> Numbers(const std::string& text, size_t count, const std::string& where) {
  std::istringstream is(text);
  std::vector<double> v;
  std::string tok;
  while (is >> tok && v.size() <= std::max<size_t>(count, 64)) {
    char* end = nullptr;
    const double d = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || !std::isfinite(d))
      throw InputError(where + ": must be " + (count ? std::to_string(count) + " " : "") + "finite numbers (got " +
                       Printable(text) + ")");
    v.push_back(d);
  }
  if ((count && v.size() != count) || v.empty())
    throw InputError(where + ": must be " + std::to_string(count) + " numbers (got " + Printable(text) + ")");
  return v;
}

Eigen::Vector3d Point(const XmlElement& e, const std::string& key, const std::string& path) {
  const std::vector<double> v = Numbers(Required(e, key, path), 3, At(path, e, key));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// Reads CoordinateDefinitions/Transform elements into a repository.
void ReadCoordinateDefinitions(const XmlElement& defs, const std::string& path, TransformRepository* repo) {
  for (const XmlElement* t : defs.Children("Transform")) {
    const std::string& from = Required(*t, "From", path);
    const std::string& to = Required(*t, "To", path);
    if (from.empty() || to.empty() || from == to)
      throw InputError(At(path, *t) + ": From and To must name two frames (got " + Printable(from) + ", " + Printable(to) + ")");
    const Eigen::Matrix4d m = ParseMatrixText(Required(*t, "Matrix", path), At(path, *t, from + "To" + to + " Matrix"));
    repo->Set({from, to}, m, true, path + ": CoordinateDefinitions " + from + "To" + to);
  }
}

bool Rigid(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-3 && R.determinant() > 0;
}

}  // namespace

bool IsXmlFile(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".xml") == 0;
}

PlusDeviceSet PlusDeviceSetFromXml(const XmlElement& root, const std::string& path) {
  if (root.name != "PlusConfiguration")
    throw InputError(path + ":" + std::to_string(root.line) + ": root element must be PlusConfiguration, a PLUS device set (got " +
                     Printable(root.name) + ")");
  PlusDeviceSet d;
  d.path = path;
  if (const XmlElement* defs = root.Child("CoordinateDefinitions")) ReadCoordinateDefinitions(*defs, path, &d.coordinate_definitions);
  if (const XmlElement* algo = root.Child("vtkPlusProbeCalibrationAlgo")) {
    for (const auto& [key, field] : {std::pair<const char*, std::string*>{"ImageCoordinateFrame", &d.image_frame},
                                     {"ProbeCoordinateFrame", &d.probe_frame},
                                     {"PhantomCoordinateFrame", &d.phantom_frame},
                                     {"ReferenceCoordinateFrame", &d.reference_frame}})
      if (const std::string* v = algo->Attribute(key)) {
        if (v->empty()) throw InputError(At(path, *algo) + ": " + key + ": must name a frame (got '')");
        *field = *v;
      }
  }
  // Segmentation hints.
  if (const XmlElement* seg = root.Child("Segmentation")) {
    if (const std::string* v = seg->Attribute("ApproximateSpacingMmPerPixel")) {
      d.approximate_spacing_mm = Numbers(*v, 1, At(path, *seg, "ApproximateSpacingMmPerPixel"))[0];
      if (!(d.approximate_spacing_mm > 0) || d.approximate_spacing_mm > 100)
        throw InputError(At(path, *seg, "ApproximateSpacingMmPerPixel") + ": must be in (0, 100] mm per pixel (got " + *v + ")");
    }
    const std::string* origin = seg->Attribute("ClipRectangleOrigin");
    const std::string* size = seg->Attribute("ClipRectangleSize");
    if (origin && size) {
      const std::vector<double> o = Numbers(*origin, 2, At(path, *seg, "ClipRectangleOrigin"));
      const std::vector<double> z = Numbers(*size, 2, At(path, *seg, "ClipRectangleSize"));
      for (double x : {o[0], o[1], z[0], z[1]})
        if (x < 0 || x > 100000 || x != std::floor(x))
          throw InputError(At(path, *seg, "ClipRectangleOrigin / ClipRectangleSize") +
                           ": must be whole pixel counts from 0 to 100000 (got " + *origin + " / " + *size + ")");
      d.clip_rectangle_px = {static_cast<int>(o[0]), static_cast<int>(o[1]), static_cast<int>(z[0]), static_cast<int>(z[1])};
    }
  }
  // The nominal spacing of TransducerOriginPixel -> TransducerOrigin, when it is a scale.
  if (const auto t = d.coordinate_definitions.Get({"TransducerOriginPixel", "TransducerOrigin"})) {
    const Eigen::Matrix3d m = t->matrix_mm.topLeftCorner<3, 3>();
    const double sx = m.col(0).norm(), sy = m.col(1).norm();
    if (sx > 1e-6 && sy > 1e-6 && (std::abs(sx - 1) > 1e-9 || std::abs(sy - 1) > 1e-9)) d.transducer_spacing_mm = {sx, sy};
  }
  // The phantom.
  const XmlElement* def = root.Child("PhantomDefinition");
  if (!def) return d;
  const std::string where = path + ":" + std::to_string(def->line) + ": PhantomDefinition";
  if (const XmlElement* desc = def->Child("Description")) {
    const std::string* name = desc->Attribute("Name");
    const std::string* version = desc->Attribute("Version");
    d.phantom_name = (name ? *name : std::string("phantom")) + (version ? " " + *version : "");
  }
  const XmlElement* geometry = def->Child("Geometry");
  if (!geometry) throw InputError(where + ": Geometry: missing (the wire patterns)");
  std::set<std::string> names;
  for (const XmlElement* pattern : geometry->Children("Pattern")) {
    const std::string& type = Required(*pattern, "Type", path);
    if (type != "NWire")
      throw InputError(At(path, *pattern, "Type") + ": must be NWire, the only pattern a freehand calibration reads (got " +
                       Printable(type) + ")");
    const std::vector<const XmlElement*> wires = pattern->Children("Wire");
    if (wires.size() != 3)
      throw InputError(At(path, *pattern) + ": an NWire pattern must have 3 Wire elements (got " + std::to_string(wires.size()) + ")");
    NWirePatternConfig n;
    std::array<std::string*, 3> slots{&n.side_a, &n.diagonal, &n.side_b};
    for (size_t i = 0; i < 3; ++i) {
      const XmlElement& w = *wires[i];
      WireConfig c;
      c.name = Required(w, "Name", path);
      if (c.name.empty()) throw InputError(At(path, w, "Name") + ": must not be empty");
      if (!names.insert(c.name).second) throw InputError(At(path, w, "Name") + ": " + Printable(c.name) + " is used twice");
      const Eigen::Vector3d front = Point(w, "EndPointFront", path), back = Point(w, "EndPointBack", path);
      if ((back - front).norm() < 1)
        throw InputError(At(path, w) + " " + Printable(c.name) + ": EndPointFront and EndPointBack must be at least 1 mm apart");
      c.from_mm = {front.x(), front.y(), front.z()};
      c.to_mm = {back.x(), back.y(), back.z()};
      d.phantom.wires.push_back(c);
      *slots[i] = c.name;
    }
    d.phantom.n_wires.push_back(n);
  }
  if (d.phantom.wires.empty()) throw InputError(where + ": Geometry: no NWire Pattern (the wires)");
  // The phantom in the reference frame (its registration).
  const auto reg = d.coordinate_definitions.Get({d.phantom_frame, d.reference_frame});
  if (!reg)
    throw InputError(path + ": CoordinateDefinitions: no " + d.phantom_frame + " to " + d.reference_frame +
                     " transform (the phantom registration the wires need)");
  if (!Rigid(reg->matrix_mm))
    throw InputError(path + ": CoordinateDefinitions " + d.phantom_frame + "To" + d.reference_frame +
                     ": must be rigid (orthonormal rotation) (got " + Printable(reg->path) + ")");
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = Eigen::Quaterniond(Eigen::Matrix3d(reg->matrix_mm.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
  X_WT.translation() = reg->matrix_mm.block<3, 1>(0, 3) * 1e-3;
  d.phantom.X_WT = CalibrationConfig::FromPose(X_WT);
  d.has_phantom = true;
  // The N-wires' geometry (parallel sides, middle wire in their plane).
  NWiresOf(d.phantom, WiresInBase(d.phantom), where);
  return d;
}

PlusDeviceSet ReadPlusDeviceSet(const std::string& path) { return PlusDeviceSetFromXml(ReadXmlFile(path), path); }

namespace {

std::string Triple(const std::array<double, 3>& p) {
  return ExactText(p[0]) + " " + ExactText(p[1]) + " " + ExactText(p[2]);
}

std::string MatrixAttribute(const Eigen::Matrix4d& m) {
  std::string s;
  for (int r = 0; r < 4; ++r) {
    s += "\n        ";
    for (int c = 0; c < 4; ++c) s += (c ? " " : "") + ExactText(m(r, c) == 0 ? 0.0 : m(r, c));
  }
  return s;
}

}  // namespace

std::string PlusDeviceSetXml(const PlusDeviceSetSpec& spec) {
  const Eigen::Isometry3d X = spec.phantom.X_WT.ToPose();
  Eigen::Matrix4d phantom_to_reference = X.matrix();
  phantom_to_reference.block<3, 1>(0, 3) *= 1e3;
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  scale(0, 0) = spec.nominal_spacing_mm[0];
  scale(1, 1) = spec.nominal_spacing_mm[1];
  scale(2, 2) = 0.5 * (spec.nominal_spacing_mm[0] + spec.nominal_spacing_mm[1]);
  std::map<std::string, const WireConfig*> wires;
  for (const WireConfig& w : spec.phantom.wires) wires[w.name] = &w;
  std::string x = "<PlusConfiguration version=\"2.3\">\n";
  x += "  <DataCollection StartupDelaySec=\"1.0\">\n    <DeviceSet Name=\"" + internal::EscapeMarkup(spec.name) +
       "\" Description=\"Written by bifurc calibrate (docs/calibration.md)\" />\n  </DataCollection>\n";
  x += "  <CoordinateDefinitions>\n";
  x += "    <Transform From=\"Phantom\" To=\"Reference\"\n      Matrix=\"" + MatrixAttribute(phantom_to_reference) + "\" />\n";
  x += "    <Transform From=\"TransducerOriginPixel\" To=\"TransducerOrigin\"\n      Matrix=\"" + MatrixAttribute(scale) + "\" />\n";
  x += "  </CoordinateDefinitions>\n";
  x += "  <Segmentation ApproximateSpacingMmPerPixel=\"" + ExactText(spec.nominal_spacing_mm[0]) + "\" />\n";
  x += "  <PhantomDefinition>\n    <Description Name=\"bifurc\" Type=\"Multi-N\" Version=\"1.0\" />\n    <Geometry>\n";
  for (const NWirePatternConfig& p : spec.phantom.n_wires) {
    x += "      <Pattern Type=\"NWire\">\n";
    for (const std::string* name : {&p.side_a, &p.diagonal, &p.side_b}) {
      const WireConfig& w = *wires.at(*name);
      x += "        <Wire Name=\"" + internal::EscapeMarkup(w.name) + "\" EndPointFront=\"" + Triple(w.from_mm) + "\" EndPointBack=\"" +
           Triple(w.to_mm) + "\" />\n";
    }
    x += "      </Pattern>\n";
  }
  x += "    </Geometry>\n  </PhantomDefinition>\n";
  x += "  <vtkPlusProbeCalibrationAlgo ImageCoordinateFrame=\"Image\" ProbeCoordinateFrame=\"Probe\"\n"
       "    PhantomCoordinateFrame=\"Phantom\" ReferenceCoordinateFrame=\"Reference\" />\n";
  x += "</PlusConfiguration>\n";
  return x;
}

namespace {

PlusCalibrationReport ReadReport(const XmlElement& report, const std::string& path) {
  PlusCalibrationReport r;
  auto number = [&](const XmlElement& e, const char* key) {
    return Numbers(Required(e, key, path), 1, At(path, e, key))[0];
  };
  auto pair = [&](const XmlElement& e, const char* key) {
    const std::vector<double> v = Numbers(Required(e, key, path), 2, At(path, e, key));
    return std::array<double, 2>{v[0], v[1]};
  };
  if (const XmlElement* s3 = report.Child("ReprojectionError3DStatistics")) {
    r.validation_mean_mm = number(*s3, "ValidationMeanMm");
    r.validation_std_mm = number(*s3, "ValidationStdDevMm");
    r.calibration_mean_mm = number(*s3, "CalibrationMeanMm");
    r.calibration_std_mm = number(*s3, "CalibrationStdDevMm");
  }
  if (const XmlElement* s2 = report.Child("ReprojectionError2DStatistics"))
    for (const XmlElement* w : s2->Children("Wire"))
      r.wires_2d.push_back({Required(*w, "Name", path), pair(*w, "ValidationMeanPx"), pair(*w, "ValidationStdDevPx")});
  auto frames = [&](const XmlElement* data, std::vector<PlusCalibrationReport::SegmentedFrame>* out) {
    if (!data) return;
    for (const XmlElement* frame : data->Children("Frame")) {
      // Frames PLUS could not segment hold nothing more.
      if (const std::string* status = frame->Attribute("SegmentationStatus"); status && *status != "OK") continue;
      PlusCalibrationReport::SegmentedFrame f;
      const XmlElement* tracked = frame->Child("TrackedFrame");
      if (!tracked) throw InputError(At(path, *frame) + ": TrackedFrame: missing (the frame's timestamp)");
      // The frame field holds the full timestamp; the attribute is rounded to 6 digits.
      f.timestamp_s = number(*tracked, "Timestamp");
      for (const XmlElement* field : tracked->Children("CustomFrameField"))
        if (const std::string* n = field->Attribute("Name"); n && *n == "Timestamp") f.timestamp_s = number(*field, "Value");
      if (const XmlElement* points = frame->Child("SegmentedPoints"))
        for (const XmlElement* p : points->Children("Point")) {
          const std::vector<double> v = Numbers(Required(*p, "Position", path), 3, At(path, *p, "Position"));
          f.points.push_back({Required(*p, "WireName", path), {v[0], v[1]}});
        }
      out->push_back(f);
    }
  };
  frames(report.Child("ValidationData"), &r.validation_frames);
  frames(report.Child("CalibrationData"), &r.calibration_frames);
  return r;
}

}  // namespace

PlusCalibrationFile ReadPlusCalibration(const std::string& path) {
  const XmlElement root = ReadXmlFile(path);
  PlusCalibrationFile out;
  if (root.name == "ProbeCalibrationResult") {
    const XmlElement* results = root.Child("CalibrationResults");
    const XmlElement* t = nullptr;
    if (results)
      for (const XmlElement* x : results->Children("Transform"))
        if (x->Attribute("From") && *x->Attribute("From") == "Image" && x->Attribute("To") && *x->Attribute("To") == "Probe") t = x;
    if (!t) throw InputError(path + ": CalibrationResults: no Transform From=\"Image\" To=\"Probe\" (the calibration)");
    out.image_to_probe_mm = ParseMatrixText(Required(*t, "Matrix", path), At(path, *t, "ImageToProbe Matrix"));
    if (const XmlElement* report = root.Child("ErrorReport")) out.report = ReadReport(*report, path);
    return out;
  }
  const PlusDeviceSet d = PlusDeviceSetFromXml(root, path);
  const auto t = d.coordinate_definitions.Get({d.image_frame, d.probe_frame});
  if (!t)
    throw InputError(path + ": CoordinateDefinitions: no " + d.image_frame + " to " + d.probe_frame +
                     " transform (the calibration; a device set holds one after PLUS's probe calibration)");
  out.image_to_probe_mm = t->matrix_mm;
  out.image_frame = d.image_frame;
  out.probe_frame = d.probe_frame;
  return out;
}

}  // namespace bifurc::formats
