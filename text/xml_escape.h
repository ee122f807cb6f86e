// Text inside XML (SVG pictures, MuJoCo's MJCF models): the five markup characters as
// entities, and the control characters XML 1.0 cannot hold at all dropped (tab, newline and
// carriage return stay), so that any name a user gave still makes a well-formed document.
#ifndef FOOTHOLD_TEXT_XML_ESCAPE_H_
#define FOOTHOLD_TEXT_XML_ESCAPE_H_

#include <string>
#include <string_view>

namespace foothold {

inline std::string XmlEscape(std::string_view text) {
  static constexpr std::string_view kMarkup = "&<>\"'";
  static constexpr const char* kEntities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (const std::size_t i = kMarkup.find(c); i != std::string_view::npos) {
      out += kEntities[i];
    } else if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') {
      out += c;
    }
  }
  return out;
}

}  // namespace foothold

#endif  // FOOTHOLD_TEXT_XML_ESCAPE_H_
