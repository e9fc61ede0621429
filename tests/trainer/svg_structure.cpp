#include "svg_structure.h"

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace puppet::test {

std::string XmlElement::attr(const std::string& key) const {
  const auto it = attributes.find(key);
  return it == attributes.end() ? "" : it->second;
}

std::vector<const XmlElement*> XmlElement::all(const std::string& wanted) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children) {
    if (c.name == wanted) out.push_back(&c);
    for (const XmlElement* d : c.all(wanted)) out.push_back(d);
  }
  return out;
}

const XmlElement* XmlElement::group(const std::string& cls) const {
  for (const XmlElement* g : all("g")) {
    if (g->attr("class") == cls) return g;
  }
  return nullptr;
}

namespace {

class Reader {
 public:
  explicit Reader(const std::string& text) : s_(text) {}

  XmlElement document() {
    skip_misc();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      const auto end = s_.find("?>", i_);
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
      skip_misc();
    }
    XmlElement root = element();
    skip_misc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("byte " + std::to_string(i_) + ": " + what);
  }
  bool at_end() const { return i_ >= s_.size(); }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  // Whitespace and comments between elements.
  void skip_misc() {
    for (;;) {
      skip_space();
      if (s_.compare(i_, 4, "<!--") != 0) return;
      const auto end = s_.find("-->", i_ + 4);
      if (end == std::string::npos) fail("unterminated comment");
      i_ = end + 3;
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (!at_end() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                         s_[i_] == '_' || s_[i_] == ':' || s_[i_] == '.')) {
      ++i_;
    }
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  // Character data up to `stop`, with entities replaced; a raw '<' or '&' alone is an error.
  std::string chars(char stop) {
    std::string out;
    while (!at_end() && s_[i_] != stop) {
      if (s_[i_] == '<') fail("'<' inside character data");
      if (s_[i_] != '&') {
        out += s_[i_++];
        continue;
      }
      const auto semi = s_.find(';', i_);
      if (semi == std::string::npos || semi - i_ > 10) fail("bad entity");
      const std::string e = s_.substr(i_ + 1, semi - i_ - 1);
      if (e == "amp")
        out += '&';
      else if (e == "lt")
        out += '<';
      else if (e == "gt")
        out += '>';
      else if (e == "quot")
        out += '"';
      else if (e == "apos")
        out += '\'';
      else if (e.size() > 1 && e[0] == '#' && e[1] != 'x' &&
               e.find_first_not_of("0123456789", 1) == std::string::npos)
        out += static_cast<char>(std::atoi(e.c_str() + 1));  // tests only use ASCII ones
      else
        fail("unknown entity &" + e + ";");
      i_ = semi + 1;
    }
    return out;
  }
  XmlElement element() {
    if (at_end() || s_[i_] != '<') fail("expected '<'");
    ++i_;
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_space();
      if (at_end()) fail("unterminated tag <" + e.name);
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      skip_space();
      if (at_end() || s_[i_] != '=') fail("attribute " + key + " without a value");
      ++i_;
      skip_space();
      if (at_end() || s_[i_] != '"') fail("attribute " + key + " not in double quotes");
      ++i_;
      std::string value = chars('"');
      if (at_end()) fail("unterminated attribute " + key);
      ++i_;
      if (!e.attributes.emplace(key, value).second) fail("attribute " + key + " twice");
    }
    for (;;) {
      e.text += chars('<');
      if (at_end()) fail("<" + e.name + "> never closed");
      if (s_.compare(i_, 4, "<!--") == 0) {
        skip_misc();
      } else if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        if (at_end() || s_[i_] != '>') fail("bad closing tag");
        ++i_;
        return e;
      } else {
        e.children.push_back(element());
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

double number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw std::runtime_error(where + ": not a number: " + text);
  return v;
}

void collect(const XmlElement& e, std::vector<SvgPoint>& out) {
  const char* const pairs[][2] = {{"x", "y"}, {"cx", "cy"}, {"x1", "y1"}, {"x2", "y2"}};
  for (const auto& p : pairs) {
    const bool has_x = e.attributes.count(p[0]) > 0, has_y = e.attributes.count(p[1]) > 0;
    if (!has_x && !has_y) continue;
    const std::string where = "<" + e.name + "> " + p[0] + "," + p[1];
    out.push_back({number(e.attr(p[0]), where), number(e.attr(p[1]), where), where});
  }
  if (e.name == "path") {
    std::istringstream d(e.attr("d"));
    std::string token;
    std::vector<double> values;
    while (d >> token) {
      if (token == "M" || token == "L" || token == "C") continue;
      if (std::isalpha(static_cast<unsigned char>(token[0]))) {
        throw std::runtime_error("path command " + token + " not understood");
      }
      if (token.back() == ',') token.pop_back();
      values.push_back(number(token, "<path> d"));
    }
    if (values.size() % 2 != 0) throw std::runtime_error("<path> d with an odd count of numbers");
    for (std::size_t k = 0; k < values.size(); k += 2)
      out.push_back({values[k], values[k + 1], "<path> d"});
  }
  for (const XmlElement& c : e.children) collect(c, out);
}

}  // namespace

XmlElement parse_xml(const std::string& text) {
  return Reader(text).document();
}

std::vector<SvgPoint> svg_points(const XmlElement& root) {
  std::vector<SvgPoint> out;
  collect(root, out);
  return out;
}

}  // namespace puppet::test
