// Test helper: is a text well-formed XML (libxml2, no network, no DTD loading), and XPath
// queries over it with the prefixes svg: (SVG) and h: (XHTML) bound.
#ifndef FOOTHOLD_TESTS_RENDER_XML_CHECK_H_
#define FOOTHOLD_TESTS_RENDER_XML_CHECK_H_

#include <string>
#include <vector>

namespace foothold::testing {

// "" when `text` is well-formed XML, else the parser's first message with its line.
std::string XmlError(const std::string& text);

// The string value of every node `xpath` selects (attributes: their value; elements: their
// text), in document order. Empty when the document does not parse.
std::vector<std::string> XPathValues(const std::string& text, const std::string& xpath);

}  // namespace foothold::testing

#endif  // FOOTHOLD_TESTS_RENDER_XML_CHECK_H_
