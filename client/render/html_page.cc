#include "html_page.h"

#include "svg.h"

namespace foothold::render {
namespace {

constexpr std::string_view kStyle = R"(
body { font-family: DejaVu Sans, Helvetica, Arial, sans-serif; margin: 16px; color: #222; }
h1 { font-size: 18px; margin: 0 0 8px 0; }
.controls { margin: 8px 0; display: flex; gap: 12px; align-items: center; }
.controls input[type=range] { width: 480px; }
.info { font-size: 13px; }
.info table { border-collapse: collapse; margin-top: 4px; }
.info td, .info th { border: 1px solid #ccd; padding: 2px 8px; text-align: right; }
.info th { background: #eef; }
.hot { color: #b00000; font-weight: bold; }
.picture { border: 1px solid #ccd; }
)";

}  // namespace

std::string HtmlPage(std::string_view title, std::string_view body, std::string_view script) {
  std::string out =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n";
  out += "<meta charset=\"utf-8\"/>\n<title>" + XmlEscape(title) + "</title>\n";
  out += "<style>";
  out += kStyle;
  out += "</style>\n</head>\n<body>\n";
  out += body;
  // The comment markers hide the CDATA brackets from a browser's HTML parser.
  out += "<script>//<![CDATA[\n";
  out += script;
  out += "\n//]]></script>\n</body>\n</html>\n";
  return out;
}

std::string ScriptJson(const nlohmann::json& value) {
  const std::string raw = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(raw.size());
  for (char c : raw) {
    switch (c) {
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace foothold::render
