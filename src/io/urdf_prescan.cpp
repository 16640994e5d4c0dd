// The URDF pre-scan (urdf_prescan.hpp): one pass over the text that reads its elements without
// recursion, then the checks that urdfdom does not make (or makes after the harm is done).
#include "urdf_prescan.hpp"

#include <tinyxml.h>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"

namespace mrm::io {
namespace {

struct Element {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  int line = 0;
  int parent = -1;  // index into the element list; -1 for a top-level element
  std::vector<int> children;

  const std::string* attribute(std::string_view name) const {
    for (const auto& [n, v] : attributes)
      if (n == name) return &v;
    return nullptr;
  }
};

std::string quoted(std::string_view s) { return "\"" + excerpt(s, 40) + "\""; }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The elements of `xml` in document order, read without recursion. A lexical error (a tag, a
// comment, an attribute not closed) throws at its line; an end tag that does not match is left to
// TinyXML's message (`mismatched` is set), the depth still bounded by counting.
class Scanner {
 public:
  Scanner(const std::string& path, const std::string& xml) : path_(path), xml_(xml) {}

  std::vector<Element> elements;
  bool mismatched = false;

  void run() {
    std::size_t pos = 0;
    if (xml_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;
    while (pos < xml_.size() && is_space(xml_[pos])) advance(pos, 1);
    if (pos == xml_.size()) fail(line_, "an XML URDF file (<robot ...>); the file is empty");
    if (xml_[pos] != '<')
      fail(line_,
           "an XML URDF file (it starts with '<': <?xml ...?> or <robot ...>); this file does not, so it is not "
           "a URDF");
    std::vector<int> open;  // indices of the elements not yet closed
    while (pos < xml_.size()) {
      const std::size_t lt = xml_.find('<', pos);
      if (lt == std::string::npos) break;
      advance(pos, lt - pos);
      const int at = line_;
      if (starts(pos, "<!--")) {
        skip_past(pos, "-->", at, "a comment closed by -->");
      } else if (starts(pos, "<![CDATA[")) {
        skip_past(pos, "]]>", at, "a CDATA section closed by ]]>");
      } else if (starts(pos, "<?")) {
        skip_past(pos, "?>", at, "a processing instruction closed by ?>");
      } else if (starts(pos, "<!")) {
        skip_past(pos, ">", at, "a declaration closed by >");
      } else if (starts(pos, "</")) {
        advance(pos, 2);
        const std::string name = read_name(pos);
        while (pos < xml_.size() && is_space(xml_[pos])) advance(pos, 1);
        if (pos == xml_.size() || xml_[pos] != '>') fail(at, "well-formed XML (an end tag closed by >)");
        advance(pos, 1);
        if (open.empty() || elements[static_cast<std::size_t>(open.back())].tag != name) mismatched = true;
        if (!open.empty()) open.pop_back();
      } else {
        advance(pos, 1);
        Element e;
        e.line = at;
        e.tag = read_name(pos);
        if (e.tag.empty()) fail(at, "well-formed XML (an element name after '<')");
        bool closed = false;
        for (;;) {
          while (pos < xml_.size() && is_space(xml_[pos])) advance(pos, 1);
          if (pos == xml_.size()) fail(at, "well-formed XML (a start tag closed by >)");
          if (starts(pos, "/>")) {
            advance(pos, 2);
            closed = true;
            break;
          }
          if (xml_[pos] == '>') {
            advance(pos, 1);
            break;
          }
          std::string name = read_name(pos);
          while (pos < xml_.size() && is_space(xml_[pos])) advance(pos, 1);
          if (name.empty() || pos == xml_.size() || xml_[pos] != '=')
            fail(at, "well-formed XML (attributes of the form name=\"value\")");
          advance(pos, 1);
          while (pos < xml_.size() && is_space(xml_[pos])) advance(pos, 1);
          if (pos == xml_.size() || (xml_[pos] != '"' && xml_[pos] != '\''))
            fail(at, "well-formed XML (attribute values in quotes)");
          const char q = xml_[pos];
          const std::size_t end = xml_.find(q, pos + 1);
          if (end == std::string::npos) fail(at, "well-formed XML (an attribute value with its closing quote)");
          std::string value = xml_.substr(pos + 1, end - pos - 1);
          advance(pos, end + 1 - pos);
          e.attributes.emplace_back(std::move(name), std::move(value));
        }
        e.parent = open.empty() ? -1 : open.back();
        const int index = static_cast<int>(elements.size());
        if (e.parent >= 0) elements[static_cast<std::size_t>(e.parent)].children.push_back(index);
        elements.push_back(std::move(e));
        if (!closed) {
          open.push_back(index);
          if (open.size() > static_cast<std::size_t>(kMaxUrdfDepth))
            fail(at, "at most " + std::to_string(kMaxUrdfDepth) +
                         " nested elements (a URDF needs 4); this element is nested deeper");
        }
      }
    }
    if (!open.empty()) mismatched = true;
  }

  [[noreturn]] void fail(int line, const std::string& expected) const { throw InputError(path_, line, "", expected); }

 private:
  const std::string& path_;
  const std::string& xml_;
  int line_ = 1;

  bool starts(std::size_t pos, std::string_view s) const { return xml_.compare(pos, s.size(), s) == 0; }
  // Moves pos by n characters, counting the lines.
  void advance(std::size_t& pos, std::size_t n) {
    for (std::size_t k = 0; k < n && pos < xml_.size(); ++k, ++pos)
      if (xml_[pos] == '\n') ++line_;
  }
  void skip_past(std::size_t& pos, std::string_view end, int at, const std::string& what) {
    const std::size_t e = xml_.find(end, pos + 2);
    if (e == std::string::npos) fail(at, "well-formed XML (" + what + ")");
    advance(pos, e + end.size() - pos);
  }
  std::string read_name(std::size_t& pos) {
    const std::size_t start = pos;
    while (pos < xml_.size() && !is_space(xml_[pos]) && xml_[pos] != '>' && xml_[pos] != '/' && xml_[pos] != '=' &&
           xml_[pos] != '<' && xml_[pos] != '"' && xml_[pos] != '\'')
      ++pos;  // a name holds no line break
    return xml_.substr(start, pos - start);
  }
};

// A whole finite number (an optional '+' is accepted, as urdfdom's reader does).
bool read_finite(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(out);
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && is_space(s[pos])) ++pos;
    const std::size_t start = pos;
    while (pos < s.size() && !is_space(s[pos])) ++pos;
    if (pos > start) out.push_back(s.substr(start, pos - start));
  }
  return out;
}

struct NumberAttribute {
  const char* element;
  const char* attribute;
  std::size_t count;  // numbers in the value
  const char* unit;
};

// What the loader reads of a <link> (inside <inertial>) and of a <joint>.
const std::vector<NumberAttribute> kInertialNumbers = {
    {"origin", "xyz", 3, "m"},       {"origin", "rpy", 3, "rad"},     {"mass", "value", 1, "kg"},
    {"inertia", "ixx", 1, "kg m^2"}, {"inertia", "ixy", 1, "kg m^2"}, {"inertia", "ixz", 1, "kg m^2"},
    {"inertia", "iyy", 1, "kg m^2"}, {"inertia", "iyz", 1, "kg m^2"}, {"inertia", "izz", 1, "kg m^2"}};
const std::vector<NumberAttribute> kJointNumbers = {{"origin", "xyz", 3, "m"},
                                                    {"origin", "rpy", 3, "rad"},
                                                    {"axis", "xyz", 3, ""},
                                                    {"limit", "lower", 1, "rad"},
                                                    {"limit", "upper", 1, "rad"},
                                                    {"limit", "effort", 1, "N m, joint side"},
                                                    {"limit", "velocity", 1, "rad/s"},
                                                    {"dynamics", "damping", 1, "N m s/rad, joint side"},
                                                    {"dynamics", "friction", 1, "N m, joint side"}};

class Checks {
 public:
  Checks(const std::string& path, const std::vector<Element>& elements) : path_(path), el_(elements) {}

  void run() {
    const Element* root = nullptr;
    for (const Element& e : el_)
      if (e.parent < 0) {
        root = &e;
        break;
      }
    if (root == nullptr) throw InputError(path_, 0, "", "a URDF (a <robot> element); the file has no element");
    for (const Element& e : el_)
      if (e.tag.rfind("xacro:", 0) == 0) xacro(e.line);  // (xmlns:xacro alone stays in expanded files)
    if (root->tag != "robot")
      throw InputError(path_, root->line, "",
                       "a URDF, whose root element is <robot>; got <" + excerpt(root->tag, 40) + ">");

    std::map<std::string, int> links;   // name -> element
    std::map<std::string, int> joints;  // name -> element
    for (int c : root->children) {
      const Element& e = at(c);
      if (e.tag != "link" && e.tag != "joint") continue;
      const std::string* name = e.attribute("name");
      if (name == nullptr) throw InputError(path_, e.line, e.tag, "a name attribute (<" + e.tag + " name=\"...\">)");
      auto& names = e.tag == "link" ? links : joints;
      if (auto [it, fresh] = names.emplace(*name, c); !fresh)
        fail(e, "a " + e.tag + " name of its own; line " + std::to_string(at(it->second).line) + " has a " + e.tag +
                    " of the same name");
      if (e.tag == "link") {
        for (int i : e.children)
          if (at(i).tag == "inertial") numbers(e, at(i), kInertialNumbers, "<inertial>");
      } else {
        numbers(e, e, kJointNumbers, "");
      }
    }

    // The joints form one tree over the links.
    std::map<std::string, std::pair<std::string, int>> parent_of;  // child link -> (parent link, joint element)
    for (const auto& [name, index] : joints) {
      const Element& j = at(index);
      const std::string parent = link_of(j, "parent", links);
      const std::string child = link_of(j, "child", links);
      if (parent == child) fail(j, "a joint between two links; its parent and child are both link " + quoted(child));
      if (auto [it, fresh] = parent_of.emplace(child, std::make_pair(parent, index)); !fresh)
        fail(j, "a tree (each link the child of one joint); link " + quoted(child) + " is also the child of joint " +
                    quoted(*at(it->second.second).attribute("name")) + " (a closed loop or cycle)");
    }
    for (const auto& [child, entry] : parent_of) {
      std::size_t steps = 0;
      for (auto p = parent_of.find(entry.first); p != parent_of.end(); p = parent_of.find(p->second.first))
        if (p->first == child || ++steps > parent_of.size())
          fail(at(entry.second),
               "a tree without cycles; following the parents of link " + quoted(child) + " comes back to it");
    }
    const Element* first_root = nullptr;
    for (const auto& [name, index] : links)
      if (parent_of.count(name) == 0) {
        if (first_root != nullptr)
          fail(at(index), "one tree: every link but one (the root) the child of a joint; link " + quoted(name) +
                              " and link " + quoted(*first_root->attribute("name")) + " are both the child of none");
        first_root = &at(index);
      }
  }

 private:
  const std::string& path_;
  const std::vector<Element>& el_;

  const Element& at(int i) const { return el_[static_cast<std::size_t>(i)]; }

  [[noreturn]] void xacro(int line) const {
    throw InputError(path_, line, "",
                     "a URDF; this is a xacro file (xacro macros), which must be expanded first: "
                     "`xacro FILE.xacro > FILE.urdf`, then name the .urdf");
  }

  [[noreturn]] void fail(const Element& e, const std::string& expected, int line = 0) const {
    throw InputError(path_, line > 0 ? line : e.line, e.tag + " " + quoted(*e.attribute("name")), expected);
  }

  std::string link_of(const Element& joint, const char* which, const std::map<std::string, int>& links) const {
    for (int c : joint.children)
      if (at(c).tag == which) {
        const std::string* l = at(c).attribute("link");
        if (l == nullptr) fail(joint, std::string("<") + which + " link=\"...\">");
        if (links.count(*l) == 0)
          fail(joint, std::string("a ") + which + " link that the file has; it has no <link name=" + quoted(*l) + ">");
        return *l;
      }
    fail(joint, std::string("a <") + which + " link=\"...\"> element");
  }

  // The numbers `wanted` of the children of `holder` (`owner`'s element or its <inertial>).
  void numbers(const Element& owner, const Element& holder, const std::vector<NumberAttribute>& wanted,
               const std::string& prefix) const {
    for (int c : holder.children) {
      const Element& e = at(c);
      for (const NumberAttribute& w : wanted) {
        if (e.tag != w.element) continue;
        const std::string* value = e.attribute(w.attribute);
        if (value == nullptr) continue;  // urdfdom's defaults and messages
        const std::vector<std::string_view> tokens = split(*value);
        bool good = tokens.size() == w.count;
        double x = 0.0;
        for (const std::string_view t : tokens) good = good && read_finite(t, x);
        if (!good) {
          const std::string what = w.count == 1 ? std::string("a finite number")
                                                : std::to_string(w.count) + " finite numbers separated by spaces";
          fail(owner,
               prefix + "<" + e.tag + " " + w.attribute + ">: " + what +
                   (*w.unit != '\0' ? std::string(" (") + w.unit + ")" : std::string()) + "; got " + quoted(*value),
               e.line);
        }
      }
    }
  }
};

}  // namespace

void prescan_urdf(const std::string& path, const std::string& xml) {
  if (xml.size() > kMaxUrdfBytes)
    throw InputError(path, 0, "",
                     "a URDF file of at most " + std::to_string(kMaxUrdfBytes >> 20) + " MiB; it has " +
                         std::to_string(xml.size()) + " bytes");
  if (xml.find('\0') != std::string::npos)
    throw InputError(path, 0, "", "an XML URDF file (text); this file holds a NUL byte, so it is not a URDF");
  Scanner scan(path, xml);
  scan.run();
  if (scan.mismatched) {  // TinyXML names the place (its depth is bounded by the scan above)
    TiXmlDocument doc;
    doc.Parse(xml.c_str());
    if (doc.Error())
      throw InputError(path, doc.ErrorRow(), "", std::string("well-formed XML (") + doc.ErrorDesc() + ")");
    scan.fail(0, "well-formed XML (each start tag closed by its end tag)");
  }
  Checks(path, scan.elements).run();
}

}  // namespace mrm::io
