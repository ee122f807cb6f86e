// A small SVG writer: elements with escaped attribute values and text, numbers without noise,
// and a world-to-picture mapping with the y axis up. Everything the CLI draws goes through it,
// so a robot, joint or surface name with <, &, " or ' in it can never break the document.
#ifndef FOOTHOLD_CLIENT_RENDER_SVG_H_
#define FOOTHOLD_CLIENT_RENDER_SVG_H_

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "text/xml_escape.h"

namespace foothold::render {

// Text safe as XML character data and as a quoted attribute value (text/xml_escape.h).
using foothold::XmlEscape;

// A coordinate or length: at most `decimals` decimals, no trailing zeros, never "-0".
std::string Num(double v, int decimals = 2);

using Attrs = std::vector<std::pair<std::string, std::string>>;

// Builds one XML element tree. Tag and attribute names are the caller's constants; values and
// text are escaped here.
class XmlWriter {
 public:
  // <tag attrs...> ... (until the matching Close).
  void Open(std::string_view tag, const Attrs& attrs = {});
  void Close();
  // <tag attrs.../>
  void Empty(std::string_view tag, const Attrs& attrs = {});
  // <tag attrs...>text</tag>
  void Leaf(std::string_view tag, const Attrs& attrs, std::string_view text);
  // Markup made by another writer (a whole element), inserted as is.
  void Raw(std::string_view markup);
  // Closes what is still open and returns the markup.
  std::string Finish();
  int depth() const { return static_cast<int>(open_.size()); }

 private:
  void Start(std::string_view tag, const Attrs& attrs);
  std::string out_;
  std::vector<std::string> open_;
};

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// An axis-aligned box in world coordinates (metres); empty until a point is added.
struct Box {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  bool empty = true;
  void Add(Point p);
  void Add(const Box& b);
  Box Padded(double margin) const;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// World (x right, y up, metres) to picture pixels (x right, y down) inside a panel whose top
// left corner is (left, top): `world` fills width x height at one scale for both axes, centred.
class Viewport {
 public:
  Viewport(const Box& world, double left, double top, double width, double height);
  double X(double wx) const { return left_ + (wx - world_.xmin) * scale_; }
  double Y(double wy) const { return top_ + (world_.ymax - wy) * scale_; }
  double Length(double metres) const { return metres * scale_; }
  double scale() const { return scale_; }
  // "x1,y1 x2,y2 ..." for a polyline or polygon.
  std::string Points(const std::vector<Point>& pts) const;
  const Box& world() const { return world_; }

 private:
  Box world_;
  double left_, top_, scale_;
};

// The root element of a standalone SVG file (width x height px), to Open first.
Attrs SvgRootAttrs(double width, double height);
// XML declaration for a standalone file.
inline constexpr std::string_view kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_SVG_H_
