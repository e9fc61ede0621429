// Reads back the SVG the project writes, as a test needs to: an element tree from a strict
// little XML reader (tags balanced and properly nested, attributes quoted and unique,
// entities only the five of XML or numeric, one root element), and every coordinate the
// drawing uses. Not a general XML parser: no DTD, no CDATA, no namespaces beyond names.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace puppet::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values with entities replaced
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, entities replaced

  std::string attr(const std::string& key) const;  // "" when absent
  // Every descendant (not this element) with this name, depth first.
  std::vector<const XmlElement*> all(const std::string& name) const;
  // The first descendant <g> whose class attribute is `cls`; nullptr when none.
  const XmlElement* group(const std::string& cls) const;
};

// Throws std::runtime_error naming the byte offset and what is wrong.
XmlElement parse_xml(const std::string& text);

struct SvgPoint {
  double x, y;
  std::string where;  // element and attribute, for messages
};

// Every point of the tree: (x, y), (cx, cy), (x1, y1), (x2, y2) and the points of each
// path's d (absolute commands M, L, C only; anything else throws).
std::vector<SvgPoint> svg_points(const XmlElement& root);

}  // namespace puppet::test
