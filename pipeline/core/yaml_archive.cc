#include "pipeline/core/yaml_archive.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "pipeline/core/file_io.h"

namespace bifurc {

namespace {
std::string FormatNumber(double v) {
  std::ostringstream os;
  // Whole numbers up to 2^53 in full (a seed's bound), others with 12 digits.
  if (v == std::floor(v) && std::abs(v) <= 9007199254740992.0) {
    os << std::fixed << std::setprecision(0) << v;
    return os.str();
  }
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

namespace {
std::string At(const std::string& file_name, const YAML::Mark& m) {
  return file_name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// What yaml-cpp accepts silently and strict loading does not: a key twice in one mapping (yaml-cpp
// keeps one of them), a second document (YAML::Load reads the first only), and anchors/aliases
// (one node shared by several keys: an override of one would change the others, and a message
// quoting an alias of aliases can grow exponentially). Walks the parser's events once.
class StrictDocumentCheck : public YAML::EventHandler {
 public:
  explicit StrictDocumentCheck(std::string file_name) : file_name_(std::move(file_name)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw InputError(At(file_name_, mark) +
                       ": a second YAML document (---): a file holds exactly one");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (ExpectingKey())
      throw InputError(At(file_name_, mark) + ": " + Path() + ": a key must be a plain string (got an empty key)");
    Leaf(mark, anchor, "~");
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw InputError(At(file_name_, mark) + ": " + Path() +
                     ": aliases (*name) are not supported: write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    Leaf(mark, anchor, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, anchor, false);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(mark, anchor, true);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;          // maps: the next node is a key
    size_t index = 0;                // sequences: the next item's index
    std::string key;                 // maps: the current key ("" for a non-scalar key)
    std::map<std::string, int> seen; // maps: scalar keys and their line
  };

  void CheckAnchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor)
      throw InputError(At(file_name_, mark) + ": " + Path() +
                       ": anchors (&name) are not supported: write the value out");
  }
  // A scalar or null: a key of the enclosing map, or a value.
  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value) {
    CheckAnchor(mark, anchor);
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key) {
      Frame& f = stack_.back();
      f.key = value;
      const auto [it, inserted] = f.seen.emplace(value, mark.line + 1);
      if (!inserted)
        throw InputError(At(file_name_, mark) + ": " + Path() + ": duplicate key (first at line " +
                         std::to_string(it->second) + ")");
      f.expect_key = false;
      return;
    }
    Done();
  }
  bool ExpectingKey() const { return !stack_.empty() && stack_.back().map && stack_.back().expect_key; }
  void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    CheckAnchor(mark, anchor);
    if (ExpectingKey())
      throw InputError(At(file_name_, mark) + ": " + Path() + ": a key must be a plain string (got a " +
                       (map ? "mapping" : "list") + ")");
    if (stack_.size() > 64)
      throw InputError(At(file_name_, mark) + ": " + Path() + ": nested deeper than 64 levels");
    Frame f;
    f.map = map;
    stack_.push_back(std::move(f));
  }
  void Close() {
    if (!stack_.empty()) stack_.pop_back();
    Done();
  }
  // A value ended: the enclosing map expects a key, the enclosing sequence its next item.
  void Done() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map) {
      f.expect_key = true;
      f.key.clear();
    } else {
      ++f.index;
    }
  }
  // Dotted path of the node being read ("document" at the top).
  std::string Path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.map) {
        if (!f.key.empty()) p += (p.empty() ? "" : ".") + Printable(f.key, 40);
      } else {
        p += "[" + std::to_string(f.index) + "]";
      }
    }
    return p.empty() ? "document" : p;
  }

  std::string file_name_;
  int documents_ = 0;
  std::vector<Frame> stack_;
};
}  // namespace

YAML::Node ParseYamlText(const std::string& text, const std::string& file_name) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StrictDocumentCheck check(file_name);
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(At(file_name, e.mark) + ": invalid YAML: " + Printable(e.msg));
  }
}

YAML::Node ParseYamlFile(const std::string& path) { return ParseYamlText(ReadTextFile(path), path); }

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
    throw InputError(where + ": " +
                     (parts.size() >= 2 ? "'" + parts[parts.size() - 2] + "' is not a mapping"
                                        : std::string("the document is not a mapping")));
  parent[parts.back()] = value;
  source->overrides[path] = where;
}

std::string YamlReader::Describe(const YAML::Node& n) {
  if (!n || n.IsNull()) return "null";
  if (n.IsScalar()) return "'" + Printable(n.Scalar(), 60) + "'";
  std::string text = EmitYaml(n);
  std::replace(text.begin(), text.end(), '\n', ' ');
  return Printable(text, 60);
}

void YamlReader::Fail(const std::string& path, const YAML::Node& node, const std::string& what,
                      const std::string& got) const {
  std::string g = got;
  std::replace(g.begin(), g.end(), '\n', ' ');
  g = Printable(g, 80);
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
      // The key as the user can read it on one line (a key may hold control characters).
      throw InputError(source_->LocationOf(path, it->first) + ": " + Printable(path, 120) +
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
  } catch (const std::out_of_range&) {
    // stod reports underflow too: a subnormal or a tiny value is a number (strtod rounds it),
    // only an overflow is out of range.
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    if (std::isinf(v)) Fail(path, n, "is out of the range of a double", Describe(n));
    used = static_cast<size_t>(end - s.c_str());
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size())
    Fail(path, n, integer ? "must be an integer" : "must be a number", Describe(n));
  if (!std::isfinite(v)) Fail(path, n, "must be finite", Describe(n));
  // Integers in decimal digits only (stod would also read 0x10, which stoull reads as 0).
  if (integer && (v != std::floor(v) || s.find_first_not_of("0123456789", s[0] == '-' || s[0] == '+') !=
                                            std::string::npos))
    Fail(path, n, "must be an integer", Describe(n));
  return v;
}

void YamlReader::CheckRange(double v, const std::string& path, const YAML::Node& n,
                            const Range& r) const {
  if (!r.Contains(v)) Fail(path, n, r.Describe(), n.Scalar());
}

void YamlReader::ReadValue(const YAML::Node& n, const std::string& path, int* v, const Range& r) {
  const double d = ReadNumber(n, path, true);
  if (!(d >= std::numeric_limits<int>::min() && d <= std::numeric_limits<int>::max()))
    Fail(path, n, "must be an integer in [-2147483648, 2147483647]", Describe(n));
  CheckRange(d, path, n, r);
  *v = static_cast<int>(d);
}

void YamlReader::ReadValue(const YAML::Node& n, const std::string& path, uint64_t* v, const Range& r) {
  const double d = ReadNumber(n, path, true);
  CheckRange(d, path, n, r);  // names the bound when there is one (seed: [0, 2^53])
  if (d < 0) Fail(path, n, "must be a non-negative integer", Describe(n));
  // The exact value from the digits (a double has 53 bits): ReadNumber checked the syntax.
  const std::string& s = n.Scalar();
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  uint64_t value = 0;
  const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size())
    Fail(path, n, "must be an integer in [0, 18446744073709551615]", Describe(n));
  // The range on the exact value too (2^53 + 1 reads as the double 2^53).
  if (r.hi < 18446744073709551615.0 &&
      (value > static_cast<uint64_t>(r.hi) || (r.hi_open && value == static_cast<uint64_t>(r.hi))))
    Fail(path, n, r.Describe(), n.Scalar());
  *v = value;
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

void KeyValueText::Append(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  out_ += buf;
}

YAML::Node YamlWriter::ToNode(double v) {
  // Shortest text that reads back to the same double.
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string s = os.str();
  for (int p = 6; p < 17; ++p) {
    std::ostringstream t;
    t << std::setprecision(p) << v;
    if (std::strtod(t.str().c_str(), nullptr) == v) {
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
