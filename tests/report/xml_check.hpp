#pragma once
// A strict little XML reader for tests: checks that a document is well-formed (one root, every tag
// closed in order, attribute values quoted, only the five predefined entities and numeric references)
// and lists its elements with their attributes, so that tests count elements and read coordinates.

#include <map>
#include <string>
#include <vector>

namespace wearplace::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // the element's own character data (entities decoded)
  int depth = 0;
};

struct XmlDocument {
  std::string error;  // empty when well-formed
  std::vector<XmlElement> elements;
  std::vector<const XmlElement*> all(const std::string& name) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& e : elements)
      if (e.name == name) out.push_back(&e);
    return out;
  }
};

inline bool decode_entities(const std::string& in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '<') return false;
    if (in[i] != '&') {
      out += in[i];
      continue;
    }
    const std::size_t semi = in.find(';', i);
    if (semi == std::string::npos) return false;
    const std::string e = in.substr(i + 1, semi - i - 1);
    if (e == "amp") out += '&';
    else if (e == "lt") out += '<';
    else if (e == "gt") out += '>';
    else if (e == "quot") out += '"';
    else if (e == "apos") out += '\'';
    else if (e.size() > 1 && e[0] == '#') out += '?';
    else return false;
    i = semi;
  }
  return true;
}

inline XmlDocument parse_xml(const std::string& s) {
  XmlDocument doc;
  std::vector<std::string> open;
  std::vector<std::size_t> open_index;
  std::size_t i = 0;
  int roots = 0;
  auto fail = [&](const std::string& why) {
    doc.error = why + " at byte " + std::to_string(i);
    return doc;
  };
  while (i < s.size()) {
    const std::size_t lt = s.find('<', i);
    const std::string text = s.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    std::string decoded;
    if (!decode_entities(text, decoded)) return fail("bad character data or entity");
    if (!open_index.empty()) doc.elements[open_index.back()].text += decoded;
    else if (text.find_first_not_of(" \t\r\n") != std::string::npos) return fail("text outside the root");
    if (lt == std::string::npos) break;
    i = lt;
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i);
      if (end == std::string::npos) return fail("unclosed comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) {
      const std::size_t end = s.find('>', i);
      if (end == std::string::npos) return fail("unclosed declaration");
      i = end + 1;
      continue;
    }
    const bool closing = s.compare(i, 2, "</") == 0;
    std::size_t j = i + (closing ? 2 : 1);
    std::string name;
    while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == ':' || s[j] == '-' || s[j] == '_')) name += s[j++];
    if (name.empty()) return fail("empty tag name");
    if (closing) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size() || s[j] != '>') return fail("bad closing tag");
      if (open.empty() || open.back() != name) return fail("</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">");
      open.pop_back();
      open_index.pop_back();
      i = j + 1;
      continue;
    }
    XmlElement e;
    e.name = name;
    e.depth = static_cast<int>(open.size());
    bool self_closing = false;
    while (true) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) return fail("unclosed tag <" + name + ">");
      if (s[j] == '>') {
        ++j;
        break;
      }
      if (s.compare(j, 2, "/>") == 0) {
        self_closing = true;
        j += 2;
        break;
      }
      std::string attr;
      while (j < s.size() && s[j] != '=' && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '>') attr += s[j++];
      if (j >= s.size() || s[j] != '=') return fail("attribute '" + attr + "' without a value in <" + name + ">");
      ++j;
      if (j >= s.size() || (s[j] != '"' && s[j] != '\'')) return fail("unquoted attribute '" + attr + "' in <" + name + ">");
      const char q = s[j++];
      const std::size_t end = s.find(q, j);
      if (end == std::string::npos) return fail("unclosed attribute value");
      std::string value;
      if (!decode_entities(s.substr(j, end - j), value)) return fail("bad entity in attribute '" + attr + "'");
      if (e.attributes.count(attr)) return fail("duplicate attribute '" + attr + "'");
      e.attributes[attr] = value;
      j = end + 1;
    }
    if (open.empty()) ++roots;
    if (roots > 1) return fail("more than one root element");
    doc.elements.push_back(e);
    if (!self_closing) {
      open.push_back(name);
      open_index.push_back(doc.elements.size() - 1);
    }
    i = j;
  }
  if (!open.empty()) return fail("<" + open.back() + "> is never closed");
  if (roots != 1) return fail("no root element");
  return doc;
}

}  // namespace wearplace::test
