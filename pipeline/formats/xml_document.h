#pragma once
/// @file
/// A small XML document tree read through Expat (Debian's libexpat1-dev; a maintained
/// streaming parser), for PLUS's XML files (plus_device_set.h): elements with their attributes
/// in file order, children and the line they start on. No DTD, no external entities: Expat
/// never loads one here, and its amplification limit stops entity expansion bombs.

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bifurc::formats {

/// One element.
struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< in file order
  std::vector<XmlElement> children;
  int line = 0;  ///< where its start tag is (1-based)

  /// The attribute's value, or nullptr.
  const std::string* Attribute(const std::string& key) const;
  /// Children named `name`, in file order.
  std::vector<const XmlElement*> Children(const std::string& name) const;
  /// The first child named `name`, or nullptr.
  const XmlElement* Child(const std::string& name) const;
};

/// Reads an XML file into its root element. At most 64 MiB and 64 levels deep.
/// @throws InputError "PATH:LINE: not well-formed XML: EXPAT'S REASON", or naming the file
///   when it cannot be read.
XmlElement ReadXmlFile(const std::string& path);

/// The same from text (`path` names it in messages).
XmlElement ParseXml(const std::string& text, const std::string& path);

}  // namespace bifurc::formats
