#include "xml_check.h"

#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <memory>

namespace foothold::testing {
namespace {

constexpr int kOptions = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;

struct DocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using Doc = std::unique_ptr<xmlDoc, DocDeleter>;

Doc Parse(const std::string& text) {
  return Doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "test.xml", "UTF-8", kOptions));
}

}  // namespace

std::string XmlError(const std::string& text) {
  xmlResetLastError();
  Doc doc = Parse(text);
  if (doc != nullptr) return "";
  const xmlError* e = xmlGetLastError();
  if (e == nullptr || e->message == nullptr) return "not well-formed";
  return "line " + std::to_string(e->line) + ": " + e->message;
}

std::vector<std::string> XPathValues(const std::string& text, const std::string& xpath) {
  std::vector<std::string> values;
  Doc doc = Parse(text);
  if (doc == nullptr) return values;
  xmlXPathContext* ctx = xmlXPathNewContext(doc.get());
  xmlXPathRegisterNs(ctx, BAD_CAST "svg", BAD_CAST "http://www.w3.org/2000/svg");
  xmlXPathRegisterNs(ctx, BAD_CAST "h", BAD_CAST "http://www.w3.org/1999/xhtml");
  xmlXPathObject* result = xmlXPathEvalExpression(BAD_CAST xpath.c_str(), ctx);
  if (result != nullptr && result->nodesetval != nullptr) {
    for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
      xmlChar* content = xmlNodeGetContent(result->nodesetval->nodeTab[i]);
      values.emplace_back(content == nullptr ? "" : reinterpret_cast<const char*>(content));
      xmlFree(content);
    }
  }
  xmlXPathFreeObject(result);
  xmlXPathFreeContext(ctx);
  return values;
}

}  // namespace foothold::testing
