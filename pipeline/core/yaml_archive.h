#pragma once
/// @file
/// Strict YAML <-> config-struct mapping through one visitor per struct (Drake's
/// `Serialize(Archive*)` pattern, written for yaml-cpp).
///
/// A config struct lists its fields once:
/// @code
///   template <typename Archive>
///   void Serialize(Archive* a) {
///     a->Visit("delta_n_px", &delta_n_px, "MEC radius below which a segment is noise",
///              Range::AtLeast(0));
///     a->Visit("erosion_rule", &erosion_rule, "erode | box_threshold");
///   }
/// @endcode
/// and optionally `void Validate() const` for cross-field checks, which throws
/// `ValidationError(relative.path, what, got)`.
///
/// The same visitor drives three archives: `YamlReader` (strict: unknown keys, wrong types,
/// out-of-range values are `InputError`s formatted `file:line:col: dotted.path: what (got V)`),
/// `YamlWriter` (the fully resolved config, loadable again) and `KeyDocWriter` (the key
/// reference in docs/).
///
/// Supported field types: bool, int, double, std::string, enums with `EnumNames`, std::array<double,N>,
/// std::vector<double>, nested structs with `Serialize`, std::vector of such structs.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pipeline/core/check.h"

namespace bifurc {

/// Names of an enum's values for YAML. Specialise with BIFURC_ENUM_NAMES.
template <typename E>
struct EnumNames;

/// Declares the YAML names of an enum: BIFURC_ENUM_NAMES(ErosionRule, {ErosionRule::kErode, "erode"}, ...)
#define BIFURC_ENUM_NAMES(Type, ...)                                      \
  template <>                                                             \
  struct EnumNames<Type> {                                                \
    static const std::vector<std::pair<Type, const char*>>& Get() {       \
      static const std::vector<std::pair<Type, const char*>> kValues = {  \
          __VA_ARGS__};                                                   \
      return kValues;                                                     \
    }                                                                     \
  }

/// The YAML name of an enum value.
template <typename E>
const char* EnumName(E value) {
  for (const auto& [v, name] : EnumNames<E>::Get())
    if (v == value) return name;
  BIFURC_CHECK_MSG(false, "enum value without a name");
}

/// "a | b | c" for an enum.
template <typename E>
std::string EnumChoices() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::Get()) {
    if (!out.empty()) out += " | ";
    out += name;
  }
  return out;
}

/// Allowed interval of a numeric field; each bound open or closed or absent. Every numeric
/// scenario key has both bounds finite, and says with `Because` what they are based on (the
/// physics, the anatomy, the UR3e, the memory): `bifurc keys` prints the reason beside the
/// key's meaning, and the test `KeyBounds.*` tries each key just past each bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  const char* basis = "";  ///< what the bounds are based on (static text), "" if unstated

  static Range Any() { return {}; }
  static Range Positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range LeftOpen(double lo, double hi) { return {lo, hi, true, false}; }
  static Range RightOpen(double lo, double hi) { return {lo, hi, false, true}; }

  /// The same interval with the reason for its bounds.
  Range Because(const char* why) const {
    Range r = *this;
    r.basis = why;
    return r;
  }
  bool Contains(double v) const;
  bool IsAny() const { return std::isinf(lo) && std::isinf(hi); }
  bool IsBounded() const { return std::isfinite(lo) && std::isfinite(hi); }
  /// "must be in (0, 90]", "must be >= 0", ... ; empty for Any.
  std::string Describe() const;
};

/// Thrown by a struct's Validate(): `path` is relative to the struct, `got` the offending value.
class ValidationError : public std::runtime_error {
 public:
  template <typename T>
  ValidationError(std::string path, const std::string& what, const T& got)
      : std::runtime_error(what), path_(std::move(path)), got_(ToText(got)) {}
  const std::string& path() const { return path_; }
  const std::string& got() const { return got_; }

  template <typename T>
  static std::string ToText(const T& v) {
    std::ostringstream os;
    os.precision(12);
    if constexpr (std::is_enum_v<T>) {
      os << EnumName(v);
    } else {
      os << v;
    }
    return os.str();
  }

 private:
  std::string path_;
  std::string got_;
};

/// Where the values of a document came from: the file name and the `--set` overrides.
struct YamlSource {
  std::string file_name;                            ///< shown in messages ("<defaults>" if none)
  std::map<std::string, std::string> overrides;     ///< dotted path -> "--set path=value"
  std::map<std::string, std::string> locations;     ///< filled by the reader: path -> location
  std::string LocationOf(const std::string& path, const YAML::Node& node) const;
};

/// Parses YAML text; syntax errors become `InputError` with file:line:col.
YAML::Node ParseYamlText(const std::string& text, const std::string& file_name);
/// Reads and parses a YAML file; a missing or unreadable file is an `InputError`.
YAML::Node ParseYamlFile(const std::string& path);
/// Applies `--set a.b.c=VALUE` (VALUE parsed as YAML) to `root`, recording it in `source`.
void ApplyOverride(YAML::Node* root, const std::string& assignment, YamlSource* source);

namespace internal {
/// A std::array or std::vector field: a list value, not a struct to recurse into.
template <typename T>
struct IsList : std::false_type {};
template <typename U, size_t N>
struct IsList<std::array<U, N>> : std::true_type {};
template <typename U>
struct IsList<std::vector<U>> : std::true_type {};
/// A nested config struct (with a Serialize): not a string, number, enum or list.
template <typename T>
constexpr bool IsConfigStruct() {
  return std::is_class_v<T> && !std::is_same_v<T, std::string> && !IsList<T>::value;
}

template <typename T, typename = void>
struct HasValidate : std::false_type {};
template <typename T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().Validate())>> : std::true_type {};
}  // namespace internal

/// Strict reader: visits a struct against a YAML map node.
class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path, YamlSource* source, Range parent_range = {})
      : node_(std::move(node)), path_(std::move(path)), source_(source),
        parent_range_(parent_range) {}

  /// The range the enclosing Visit gave this struct (a Distribution's values share the range
  /// of the parameter it describes); Any at the top.
  const Range& ParentRange() const { return parent_range_; }

  /// Reads every field of `value` from the node, rejects unknown keys, then runs
  /// `value->Validate()` if the struct has one, turning a ValidationError into an InputError
  /// at the offending key's location.
  template <typename T>
  void ReadStruct(T* value) {
    if (node_ && !node_.IsNull()) {
      if (!node_.IsMap()) Fail(path_, node_, "must be a mapping of keys", Describe(node_));
      value->Serialize(this);
      RejectUnknownKeys();
    }
    if constexpr (internal::HasValidate<T>::value) {
      try {
        value->Validate();
      } catch (const ValidationError& e) {
        FailValidation(e);
      }
    }
  }

  template <typename T>
  void Visit(const char* key, T* value, const char* doc = "", Range range = Range::Any()) {
    const YAML::Node child = node_[key];
    visited_.push_back(key);
    const std::string path = Join(path_, key);
    if (!child) return;
    source_->locations[path] = source_->LocationOf(path, child);
    ReadValue(child, path, value, range);
  }

 private:
  static std::string Join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }
  static std::string Describe(const YAML::Node& n);
  [[noreturn]] void Fail(const std::string& path, const YAML::Node& node, const std::string& what,
                         const std::string& got) const;
  void RejectUnknownKeys() const;
  [[noreturn]] void FailValidation(const ValidationError& e) const;

  double ReadNumber(const YAML::Node& n, const std::string& path, bool integer) const;
  void CheckRange(double v, const std::string& path, const YAML::Node& n, const Range& r) const;

  void ReadValue(const YAML::Node& n, const std::string& path, double* v, const Range& r) {
    *v = ReadNumber(n, path, false);
    CheckRange(*v, path, n, r);
  }
  void ReadValue(const YAML::Node& n, const std::string& path, int* v, const Range& r);
  void ReadValue(const YAML::Node& n, const std::string& path, uint64_t* v, const Range& r);
  void ReadValue(const YAML::Node& n, const std::string& path, bool* v, const Range&);
  void ReadValue(const YAML::Node& n, const std::string& path, std::string* v, const Range&);
  template <size_t N>
  void ReadValue(const YAML::Node& n, const std::string& path, std::array<double, N>* v,
                 const Range& r) {
    if (!n.IsSequence() || n.size() != N)
      Fail(path, n, "must be a list of " + std::to_string(N) + " numbers", Describe(n));
    for (size_t i = 0; i < N; ++i) {
      (*v)[i] = ReadNumber(n[i], path, false);
      CheckRange((*v)[i], path, n[i], r);
    }
  }
  void ReadValue(const YAML::Node& n, const std::string& path, std::vector<double>* v,
                 const Range& r) {
    if (!n.IsSequence()) Fail(path, n, "must be a list of numbers", Describe(n));
    v->clear();
    for (size_t i = 0; i < n.size(); ++i) {
      v->push_back(ReadNumber(n[i], path, false));
      CheckRange(v->back(), path, n[i], r);
    }
  }
  template <typename T>
  void ReadValue(const YAML::Node& n, const std::string& path, std::vector<T>* v, const Range&) {
    if (!n.IsSequence()) Fail(path, n, "must be a list", Describe(n));
    v->clear();
    for (size_t i = 0; i < n.size(); ++i) {
      T item{};
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      YamlReader sub(n[i], item_path, source_);
      sub.ReadStruct(&item);
      v->push_back(std::move(item));
    }
  }
  template <typename T>
  void ReadValue(const YAML::Node& n, const std::string& path, T* v, const Range& r) {
    if constexpr (std::is_enum_v<T>) {
      if (!n.IsScalar()) Fail(path, n, "must be one of " + EnumChoices<T>(), Describe(n));
      for (const auto& [value, name] : EnumNames<T>::Get()) {
        if (n.Scalar() == name) {
          *v = value;
          return;
        }
      }
      Fail(path, n, "must be one of " + EnumChoices<T>(), n.Scalar());
    } else {
      YamlReader sub(n, path, source_, r);
      sub.ReadStruct(v);
    }
  }

  YAML::Node node_;
  std::string path_;
  YamlSource* source_;
  Range parent_range_;
  std::vector<std::string> visited_;
};

/// Writes a struct as a YAML node (every field, resolved values).
class YamlWriter {
 public:
  template <typename T>
  static YAML::Node Write(const T& value) {
    YamlWriter w;
    const_cast<T&>(value).Serialize(&w);
    return w.node_;
  }

  template <typename T>
  void Visit(const char* key, T* value, const char* = "", Range = Range::Any()) {
    node_[key] = ToNode(*value);
  }
  static Range ParentRange() { return {}; }

 private:
  YamlWriter() : node_(YAML::NodeType::Map) {}
  static YAML::Node ToNode(double v);
  static YAML::Node ToNode(int v) { return YAML::Node(v); }
  static YAML::Node ToNode(uint64_t v) { return YAML::Node(v); }
  static YAML::Node ToNode(bool v) { return YAML::Node(v); }
  static YAML::Node ToNode(const std::string& v) { return YAML::Node(v); }
  template <size_t N>
  static YAML::Node ToNode(const std::array<double, N>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (double x : v) n.push_back(ToNode(x));
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  }
  static YAML::Node ToNode(const std::vector<double>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (double x : v) n.push_back(ToNode(x));
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  }
  template <typename T>
  static YAML::Node ToNode(const std::vector<T>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const T& x : v) n.push_back(Write(x));
    return n;
  }
  template <typename T>
  static YAML::Node ToNode(const T& v) {
    if constexpr (std::is_enum_v<T>) {
      return YAML::Node(std::string(EnumName(v)));
    } else {
      return Write(v);
    }
  }

  YAML::Node node_;
};

/// The resolved values of chosen keys as text, for cache keys: every leaf key at or under one
/// of `paths` (dotted keys or sections: "phantom", "pipeline.delta_s_px"), in visit order, as
/// "dotted.key=value\n", numbers exactly (17 significant digits), strings with their length
/// (so that no two value lists give the same text). A path that names no key of the struct
/// is a programming error (an always-on check), so that a misspelt declaration cannot read
/// nothing silently. Only the sections a path reaches are visited.
class KeyValueText {
 public:
  template <typename T>
  static std::string Of(const T& value, const std::vector<std::string>& paths) {
    KeyValueText w(&paths);
    const_cast<T&>(value).Serialize(&w);
    for (size_t i = 0; i < paths.size(); ++i)
      BIFURC_CHECK_MSG(w.matched_[i], "KeyValueText: '" << paths[i] << "' names no key");
    return w.out_;
  }

  static Range ParentRange() { return {}; }

  template <typename T>
  void Visit(const char* key, T* value, const char* = "", Range = Range::Any()) {
    const std::string path = prefix_.empty() ? std::string(key) : prefix_ + "." + key;
    bool inside = false, above = false;
    for (size_t i = 0; i < paths_->size(); ++i) {
      const std::string& p = (*paths_)[i];
      if (Within(path, p)) {
        inside = true;
        matched_[i] = true;
      } else if (Within(p, path)) {
        above = true;  // a requested key lies below this one
      }
    }
    if (!inside && !above) return;
    if constexpr (IsStruct<T>()) {
      KeyValueText sub(paths_, path, inside);
      value->Serialize(&sub);
      out_ += sub.out_;
      for (size_t i = 0; i < matched_.size(); ++i) matched_[i] = matched_[i] || sub.matched_[i];
    } else if (inside || all_) {
      out_ += path;
      out_ += '=';
      Append(*value);
      out_ += '\n';
    }
  }

 private:
  explicit KeyValueText(const std::vector<std::string>* paths)
      : paths_(paths), matched_(paths->size(), false) {}
  KeyValueText(const std::vector<std::string>* paths, std::string prefix, bool all)
      : paths_(paths), prefix_(std::move(prefix)), all_(all), matched_(paths->size(), false) {}
  // `path` is `p` or lies under it.
  static bool Within(const std::string& path, const std::string& p) {
    return path.size() >= p.size() && path.compare(0, p.size(), p) == 0 &&
           (path.size() == p.size() || path[p.size()] == '.');
  }
  template <typename T>
  static constexpr bool IsStruct() {
    return internal::IsConfigStruct<T>();
  }

  void Append(double v);
  void Append(int v) { out_ += std::to_string(v); }
  void Append(uint64_t v) { out_ += std::to_string(v); }
  void Append(bool v) { out_ += v ? "true" : "false"; }
  void Append(const std::string& v) { out_ += std::to_string(v.size()) + ":" + v; }
  template <typename U, size_t N>
  void Append(const std::array<U, N>& v) {
    out_ += '[';
    for (const U& x : v) {
      Append(x);
      out_ += ',';
    }
    out_ += ']';
  }
  template <typename U>
  void Append(const std::vector<U>& v) {
    out_ += '[';
    for (const U& x : v) {
      if constexpr (IsStruct<U>()) {
        const std::vector<std::string> all = {""};
        KeyValueText sub(&all, "", true);
        const_cast<U&>(x).Serialize(&sub);
        out_ += '{' + sub.out_ + '}';
      } else {
        Append(x);
      }
      out_ += ',';
    }
    out_ += ']';
  }
  template <typename E>
  void Append(const E& v) {
    static_assert(std::is_enum_v<E>, "KeyValueText: unsupported field type");
    out_ += EnumName(v);
  }

  const std::vector<std::string>* paths_;
  std::string prefix_;
  bool all_ = false;  ///< every leaf below prefix_ is wanted
  std::vector<bool> matched_;
  std::string out_;
};

/// One row of the key reference: dotted key, type, default, allowed values, description.
struct KeyDoc {
  std::string key, type, default_value, allowed, doc;
  bool numeric = false;  ///< number, integer or a list of numbers (range applies to each)
  bool integer = false;  ///< integer key
  size_t elements = 0;   ///< numbers in a fixed-size list key (0: a scalar or a free list)
  Range range;           ///< the declared interval (numeric keys)
};

/// Lists every key of a struct with its default and documentation (for docs and `bifurc keys`).
class KeyDocWriter {
 public:
  template <typename T>
  static std::vector<KeyDoc> List(const T& value, const std::string& prefix,
                                  Range parent_range = {}) {
    KeyDocWriter w(prefix, parent_range);
    const_cast<T&>(value).Serialize(&w);
    return w.rows_;
  }

  const Range& ParentRange() const { return parent_range_; }

  template <typename T>
  void Visit(const char* key, T* value, const char* doc = "", Range range = Range::Any()) {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if constexpr (IsStruct<T>()) {
      auto sub = List(*value, path, range);
      rows_.insert(rows_.end(), sub.begin(), sub.end());
    } else {
      KeyDoc row;
      row.key = path;
      row.doc = doc;
      if (range.basis[0] != '\0') row.doc += std::string(" (bounds: ") + range.basis + ")";
      row.allowed = range.Describe();
      row.range = range;
      row.numeric = IsNumeric<T>::value;
      row.integer = std::is_same_v<T, int> || std::is_same_v<T, uint64_t>;
      if constexpr (IsArray<T>::value) row.elements = std::tuple_size_v<T>;
      row.type = TypeName(value);
      if constexpr (std::is_enum_v<T>) row.allowed = EnumChoices<T>();
      YAML::Emitter e;
      e << YAML::Flow << YamlWriterShim(*value);
      row.default_value = e.c_str();
      rows_.push_back(row);
    }
  }

 private:
  KeyDocWriter(std::string prefix, Range parent_range)
      : prefix_(std::move(prefix)), parent_range_(parent_range) {}
  template <typename T>
  static constexpr bool IsStruct() {
    return std::is_class_v<T> && !std::is_same_v<T, std::string> &&
           !std::is_same_v<T, std::vector<double>> && !IsArray<T>::value && !IsVector<T>::value;
  }
  template <typename T>
  struct IsArray : std::false_type {};
  template <size_t N>
  struct IsArray<std::array<double, N>> : std::true_type {};
  template <typename T>
  struct IsVector : std::false_type {};
  template <typename U>
  struct IsVector<std::vector<U>> : std::true_type {};
  template <typename T>
  struct IsNumeric
      : std::bool_constant<std::is_same_v<T, double> || std::is_same_v<T, int> ||
                           std::is_same_v<T, uint64_t> || std::is_same_v<T, std::vector<double>> ||
                           IsArray<T>::value> {};

  template <typename T>
  static YAML::Node YamlWriterShim(const T& v);
  static std::string TypeName(const double*) { return "number"; }
  static std::string TypeName(const int*) { return "integer"; }
  static std::string TypeName(const uint64_t*) { return "integer"; }
  static std::string TypeName(const bool*) { return "bool"; }
  static std::string TypeName(const std::string*) { return "string"; }
  template <size_t N>
  static std::string TypeName(const std::array<double, N>*) {
    return "[" + std::to_string(N) + " numbers]";
  }
  static std::string TypeName(const std::vector<double>*) { return "[numbers]"; }
  template <typename T>
  static std::string TypeName(const T*) {
    if constexpr (std::is_enum_v<T>) return "enum";
    return "list";
  }

  std::string prefix_;
  Range parent_range_;
  std::vector<KeyDoc> rows_;
};

namespace internal {
/// A one-field struct so that YamlWriter can turn any supported value into a node.
template <typename T>
struct ValueHolder {
  T value;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("v", &value);
  }
};
}  // namespace internal

template <typename T>
YAML::Node KeyDocWriter::YamlWriterShim(const T& v) {
  internal::ValueHolder<T> h{v};
  return YamlWriter::Write(h)["v"];
}

/// Reads `node` (the value at dotted `path`, "" for the root) into `value` strictly, with
/// every nested struct's Validate().
template <typename T>
void ReadConfig(const YAML::Node& node, const std::string& path, YamlSource* source, T* value) {
  YamlReader reader(node, path, source);
  reader.ReadStruct(value);
}

/// Emits a node as block YAML text.
std::string EmitYaml(const YAML::Node& node);

/// Markdown table of key docs.
std::string KeyDocsMarkdown(const std::vector<KeyDoc>& rows);

}  // namespace bifurc
