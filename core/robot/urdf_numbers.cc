#include "core/robot/urdf_numbers.h"

#include <tinyxml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "text/quote.h"

namespace foothold::robot {
namespace {

struct Attribute {
  const char* name;
  int count;  // numbers it holds
};

// Whitespace-separated finite decimal numbers, exactly `count` of them.
bool FiniteNumbers(const std::string& text, int count) {
  const char* p = text.c_str();
  for (int i = 0; i < count; ++i) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') return false;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    const std::string word(p, static_cast<std::size_t>(end - p));
    if (end == p || !std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0) ||
        word.find_first_of("xXnNiI") != std::string::npos) {
      return false;  // not a number, an overflow, hexadecimal, nan or inf
    }
    p = end;
    if (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') return false;
  }
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
  return *p == '\0';
}

absl::Status CheckElement(const TiXmlElement* e, const std::string& owner,
                          const std::vector<Attribute>& attributes) {
  if (e == nullptr) return absl::OkStatus();
  for (const Attribute& a : attributes) {
    const char* text = e->Attribute(a.name);
    if (text == nullptr || FiniteNumbers(text, a.count)) continue;
    return absl::InvalidArgumentError(absl::StrCat(
        "URDF ", owner, " <", e->Value(), " ", a.name, "=...>: ", QuoteText(text), " is not ",
        a.count == 1 ? "a finite number" : absl::StrCat(a.count, " finite numbers")));
  }
  return absl::OkStatus();
}

const std::vector<Attribute> kOrigin = {{"xyz", 3}, {"rpy", 3}};

}  // namespace

absl::Status CheckUrdfNumbers(const TiXmlElement& robot) {
  for (const TiXmlElement* link = robot.FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const std::string owner = absl::StrCat("link ", QuoteText(name != nullptr ? name : ""));
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) continue;
    for (const absl::Status& s :
         {CheckElement(inertial->FirstChildElement("origin"), owner, kOrigin),
          CheckElement(inertial->FirstChildElement("mass"), owner, {{"value", 1}}),
          CheckElement(inertial->FirstChildElement("inertia"), owner,
                       {{"ixx", 1}, {"ixy", 1}, {"ixz", 1}, {"iyy", 1}, {"iyz", 1}, {"izz", 1}})}) {
      if (!s.ok()) return s;
    }
  }
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    const std::string owner = absl::StrCat("joint ", QuoteText(name != nullptr ? name : ""));
    for (const absl::Status& s :
         {CheckElement(joint->FirstChildElement("origin"), owner, kOrigin),
          CheckElement(joint->FirstChildElement("axis"), owner, {{"xyz", 3}}),
          CheckElement(joint->FirstChildElement("limit"), owner,
                       {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}})}) {
      if (!s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace foothold::robot
