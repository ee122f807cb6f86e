#include "svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace foothold::render {

std::string Num(double v, int decimals) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

void XmlWriter::Start(std::string_view tag, const Attrs& attrs) {
  out_ += '<';
  out_ += tag;
  for (const auto& [name, value] : attrs) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    out_ += XmlEscape(value);
    out_ += '"';
  }
}

void XmlWriter::Open(std::string_view tag, const Attrs& attrs) {
  Start(tag, attrs);
  out_ += ">\n";
  open_.emplace_back(tag);
}

void XmlWriter::Close() {
  if (open_.empty()) return;
  out_ += "</" + open_.back() + ">\n";
  open_.pop_back();
}

void XmlWriter::Empty(std::string_view tag, const Attrs& attrs) {
  Start(tag, attrs);
  out_ += "/>\n";
}

void XmlWriter::Leaf(std::string_view tag, const Attrs& attrs, std::string_view text) {
  Start(tag, attrs);
  out_ += '>';
  out_ += XmlEscape(text);
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
}

void XmlWriter::Raw(std::string_view markup) { out_ += markup; }

std::string XmlWriter::Finish() {
  while (!open_.empty()) Close();
  return std::move(out_);
}

void Box::Add(Point p) {
  if (empty) {
    xmin = xmax = p.x;
    ymin = ymax = p.y;
    empty = false;
    return;
  }
  xmin = std::min(xmin, p.x);
  xmax = std::max(xmax, p.x);
  ymin = std::min(ymin, p.y);
  ymax = std::max(ymax, p.y);
}

void Box::Add(const Box& b) {
  if (b.empty) return;
  Add(Point{b.xmin, b.ymin});
  Add(Point{b.xmax, b.ymax});
}

Box Box::Padded(double margin) const {
  Box b = *this;
  b.xmin -= margin;
  b.xmax += margin;
  b.ymin -= margin;
  b.ymax += margin;
  return b;
}

Viewport::Viewport(const Box& world, double left, double top, double width, double height)
    : world_(world), left_(left), top_(top) {
  // A degenerate box (one point, a flat line) still gets a finite scale.
  const double w = std::max(world.width(), 1e-6);
  const double h = std::max(world.height(), 1e-6);
  scale_ = std::min(width / w, height / h);
  // Centre the world box in the panel.
  left_ += (width - w * scale_) / 2;
  top_ += (height - h * scale_) / 2;
}

std::string Viewport::Points(const std::vector<Point>& pts) const {
  std::string s;
  for (const Point& p : pts) {
    if (!s.empty()) s += ' ';
    s += Num(X(p.x)) + "," + Num(Y(p.y));
  }
  return s;
}

Attrs SvgRootAttrs(double width, double height) {
  return {{"xmlns", "http://www.w3.org/2000/svg"},
          {"width", Num(width)},
          {"height", Num(height)},
          {"viewBox", "0 0 " + Num(width) + " " + Num(height)},
          {"font-family", "DejaVu Sans, Helvetica, Arial, sans-serif"}};
}

}  // namespace foothold::render
