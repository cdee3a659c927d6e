#include "pipeline/formats/xml_document.h"

#include <expat.h>

#include <filesystem>
#include <system_error>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"

namespace bifurc::formats {

namespace {

constexpr size_t kMaxBytes = size_t{64} << 20;
constexpr int kMaxDepth = 64;

// The parse under construction: a stack of open elements and the first problem found.
struct Builder {
  XML_Parser parser = nullptr;
  XmlElement root;
  bool have_root = false;
  std::vector<XmlElement*> open;
  std::string problem;

  void Stop(const std::string& why) {
    if (problem.empty()) problem = why;
    XML_StopParser(parser, XML_FALSE);
  }
};

void XMLCALL OnStart(void* data, const XML_Char* name, const XML_Char** attributes) {
  Builder& b = *static_cast<Builder*>(data);
  if (static_cast<int>(b.open.size()) >= kMaxDepth) return b.Stop("elements nested deeper than " + std::to_string(kMaxDepth));
  XmlElement e;
  e.name = name;
  e.line = static_cast<int>(XML_GetCurrentLineNumber(b.parser));
  for (int i = 0; attributes[i]; i += 2) e.attributes.emplace_back(attributes[i], attributes[i + 1]);
  if (b.open.empty()) {
    b.root = std::move(e);
    b.have_root = true;
    b.open.push_back(&b.root);
  } else {
    std::vector<XmlElement>& siblings = b.open.back()->children;
    siblings.push_back(std::move(e));
    b.open.push_back(&siblings.back());
  }
}

void XMLCALL OnEnd(void* data, const XML_Char*) {
  Builder& b = *static_cast<Builder*>(data);
  if (!b.open.empty()) b.open.pop_back();
}

void XMLCALL OnDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  static_cast<Builder*>(data)->Stop("a DOCTYPE declaration (PLUS's files have none; entities are not read)");
}

}  // namespace

const std::string* XmlElement::Attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::Children(const std::string& n) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children)
    if (c.name == n) out.push_back(&c);
  return out;
}

const XmlElement* XmlElement::Child(const std::string& n) const {
  for (const XmlElement& c : children)
    if (c.name == n) return &c;
  return nullptr;
}

XmlElement ParseXml(const std::string& text, const std::string& path) {
  if (text.size() > kMaxBytes) throw InputError(path + ": larger than 64 MiB (not a PLUS XML file)");
  Builder b;
  b.parser = XML_ParserCreate(nullptr);
  BIFURC_CHECK(b.parser != nullptr);
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, OnStart, OnEnd);
  XML_SetStartDoctypeDeclHandler(b.parser, OnDoctype);
  const XML_Status status = XML_Parse(b.parser, text.data(), static_cast<int>(text.size()), XML_TRUE);
  const int line = static_cast<int>(XML_GetCurrentLineNumber(b.parser));
  const std::string reason = status == XML_STATUS_ERROR ? XML_ErrorString(XML_GetErrorCode(b.parser)) : "";
  XML_ParserFree(b.parser);
  if (!b.problem.empty()) throw InputError(path + ":" + std::to_string(line) + ": not read: " + b.problem);
  if (status != XML_STATUS_OK) throw InputError(path + ":" + std::to_string(line) + ": not well-formed XML: " + reason);
  if (!b.have_root) throw InputError(path + ": no XML element");
  return std::move(b.root);
}

XmlElement ReadXmlFile(const std::string& path) {
  if (const FileProblem p = CheckRegularFile(path)) throw InputError(path + ": " + p.reason);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes) throw InputError(path + ": larger than 64 MiB (not a PLUS XML file)");
  return ParseXml(ReadTextFile(path), path);
}

}  // namespace bifurc::formats
