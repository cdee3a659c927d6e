#include "pipeline/yaml_archive.h"

#include <algorithm>
#include <fstream>
#include <iomanip>

namespace bifurc {

namespace {
std::string FormatNumber(double v) {
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}
}  // namespace

bool Range::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::Describe() const {
  if (IsAny()) return "";
  if (std::isinf(hi)) return std::string("must be ") + (lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (std::isinf(lo)) return std::string("must be ") + (hi_open ? "< " : "<= ") + FormatNumber(hi);
  return std::string("must be in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
         FormatNumber(hi) + (hi_open ? ")" : "]");
}

std::string YamlSource::LocationOf(const std::string& path, const YAML::Node& node) const {
  auto it = overrides.find(path);
  if (it != overrides.end()) return it->second;
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file_name;
  return file_name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

YAML::Node ParseYamlText(const std::string& text, const std::string& file_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": invalid YAML: " + e.msg);
  }
}

YAML::Node ParseYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return ParseYamlText(ss.str(), path);
}

void ApplyOverride(YAML::Node* root, const std::string& assignment, YamlSource* source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected KEY=VALUE (e.g. pipeline.delta_n_px=4)");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const std::string where = "--set " + assignment;
  YAML::Node value = ParseYamlText(text.empty() ? "\"\"" : text, where);

  // Walk/create the maps along the dotted path. yaml-cpp nodes are handles: assigning
  // through them edits the document in place.
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& p : parts)
    if (p.empty()) throw InputError(where + ": empty key segment in '" + path + "'");
  if (!*root || root->IsNull()) *root = YAML::Node(YAML::NodeType::Map);
  std::vector<YAML::Node> chain{*root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    if (!cur.IsMap()) throw InputError(where + ": '" + parts[i] + "' is not inside a mapping");
    YAML::Node next = cur[parts[i]];
    if (!next || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[parts[i]];
    }
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (!parent.IsMap())
    throw InputError(where + ": '" + parts[parts.size() - 2] + "' is not a mapping");
  parent[parts.back()] = value;
  source->overrides[path] = where;
}

std::string YamlReader::Describe(const YAML::Node& n) {
  if (!n || n.IsNull()) return "null";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return EmitYaml(n);
}

void YamlReader::Fail(const std::string& path, const YAML::Node& node, const std::string& what,
                      const std::string& got) const {
  std::string g = got;
  std::replace(g.begin(), g.end(), '\n', ' ');
  throw InputError(source_->LocationOf(path, node) + ": " + (path.empty() ? "document" : path) +
                   ": " + what + " (got " + g + ")");
}

void YamlReader::RejectUnknownKeys() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (std::find(visited_.begin(), visited_.end(), key) == visited_.end()) {
      std::string known;
      for (const auto& k : visited_) known += (known.empty() ? "" : ", ") + k;
      const std::string path = Join(path_, key);
      throw InputError(source_->LocationOf(path, it->first) + ": " + path +
                       ": unknown key (known keys here: " + known + ")");
    }
  }
}

void YamlReader::FailValidation(const ValidationError& e) const {
  const std::string full = Join(path_, e.path());
  auto it = source_->locations.find(full);
  const std::string where = it != source_->locations.end() ? it->second : source_->file_name;
  throw InputError(where + ": " + full + ": " + e.what() + " (got " + e.got() + ")");
}

double YamlReader::ReadNumber(const YAML::Node& n, const std::string& path, bool integer) const {
  if (!n.IsScalar()) Fail(path, n, integer ? "must be an integer" : "must be a number", Describe(n));
  const std::string& s = n.Scalar();
  static const char* kNonFinite[] = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "-.inf",
                                     "-.Inf", "-.INF", "+.inf", "+.Inf", "+.INF"};
  for (const char* nf : kNonFinite)
    if (s == nf) Fail(path, n, "must be finite", Describe(n));
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size())
    Fail(path, n, integer ? "must be an integer" : "must be a number", Describe(n));
  if (!std::isfinite(v)) Fail(path, n, "must be finite", Describe(n));
  if (integer && (v != std::floor(v) || s.find_first_of(".eE") != std::string::npos))
    Fail(path, n, "must be an integer", Describe(n));
  return v;
}

void YamlReader::CheckRange(double v, const std::string& path, const YAML::Node& n,
                            const Range& r) const {
  if (!r.Contains(v)) Fail(path, n, r.Describe(), n.Scalar());
}

void YamlReader::ReadValue(const YAML::Node& n, const std::string& path, bool* v, const Range&) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") { *v = true; return; }
    if (s == "false") { *v = false; return; }
  }
  Fail(path, n, "must be true or false", Describe(n));
}

void YamlReader::ReadValue(const YAML::Node& n, const std::string& path, std::string* v,
                           const Range&) {
  if (!n.IsScalar()) Fail(path, n, "must be a string", Describe(n));
  *v = n.Scalar();
}

YAML::Node YamlWriter::ToNode(double v) {
  // Shortest text that reads back to the same double.
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string s = os.str();
  for (int p = 6; p < 17; ++p) {
    std::ostringstream t;
    t << std::setprecision(p) << v;
    if (std::stod(t.str()) == v) {
      s = t.str();
      break;
    }
  }
  YAML::Node n;
  n = s;
  return n;
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return e.c_str();
}

std::string KeyDocsMarkdown(const std::vector<KeyDoc>& rows) {
  // Pipes inside a cell would end it.
  auto cell = [](std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::ostringstream os;
  os << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    os << "| `" << r.key << "` | " << cell(r.type) << " | `" << cell(r.default_value) << "` | "
       << cell(r.allowed) << " | " << cell(r.doc) << " |\n";
  }
  return os.str();
}

}  // namespace bifurc
