#include "recovery_map_figure.h"

#include <algorithm>
#include <map>

#include "html_page.h"
#include "svg.h"

namespace foothold::render {
namespace {

constexpr double kNameWidth = 250;
constexpr double kBarWidth = 420;
constexpr double kRow = 22;
constexpr double kTop = 78;
constexpr const char* kVertexColour = "#1f4e8c";
constexpr const char* kEdgeColour = "#e07b00";
constexpr double kCoverageHeight = 60;  // the tallest bar of the ground strip
constexpr double kCoverageBlock = kCoverageHeight + 56;

std::string Limits(const v1::RecoveryExport& e) {
  std::map<std::string, double> sorted(e.build_limits().begin(), e.build_limits().end());
  std::string s;
  for (const auto& [joint, nm] : sorted) s += (s.empty() ? "" : ", ") + joint + " " + Num(nm, 1);
  return s.empty() ? "-" : s + " Nm";
}

// Below the states: the ground's arc length across, a tick at every lattice position and a bar
// of the vertex contacts nearest it, so an adaptive lattice shows where it is fine.
void CoverageStrip(XmlWriter& svg, const v1::RecoveryExport& e, double top) {
  const int n = std::min(e.lattice_positions_size(), e.contacts_at_size());
  if (n == 0) return;
  const double length = std::max(e.lattice_positions(n - 1), 1e-9);
  int most = 1;
  for (int i = 0; i < n; ++i) most = std::max(most, e.contacts_at(i));
  const double base = top + 18 + kCoverageHeight;
  svg.Open("g", {{"class", "coverage"},
                 {"data-positions", std::to_string(n)},
                 {"data-coarsest-step", Num(e.coarsest_step(), 3)}});
  svg.Leaf("text", {{"x", "12"}, {"y", Num(top + 12)}, {"font-size", "11"}},
           std::string("vertex contacts along the ground, at each of ") + std::to_string(n) +
               (e.coarsest_step() > 0.0
                    ? " adaptive lattice positions (spacing " + Num(e.lattice_step(), 3) + " to " +
                          Num(e.coarsest_step(), 3) + " m)"
                    : " lattice positions (every " + Num(e.lattice_step(), 3) + " m)"));
  for (int i = 0; i < n; ++i) {
    const double x = kNameWidth + kBarWidth * e.lattice_positions(i) / length;
    const double h = kCoverageHeight * e.contacts_at(i) / most;
    svg.Empty("line", {{"x1", Num(x)},
                       {"y1", Num(base)},
                       {"x2", Num(x)},
                       {"y2", Num(base + 5)},
                       {"stroke", "#555555"},
                       {"stroke-width", "0.6"}});
    if (h > 0.0) {
      svg.Empty("rect", {{"x", Num(x - 1)},
                         {"y", Num(base - h)},
                         {"width", "2"},
                         {"height", Num(h)},
                         {"fill", kVertexColour}});
    }
  }
  for (const auto& [at, label] :
       {std::pair{0.0, std::string("0 m")}, std::pair{length, Num(length, 2) + " m"}}) {
    svg.Leaf("text",
             {{"x", Num(kNameWidth + kBarWidth * at / length)},
              {"y", Num(base + 16)},
              {"font-size", "9"},
              {"text-anchor", "middle"}},
             label);
  }
  svg.Close();
}

}  // namespace

std::string RecoveryMapSvgElement(const std::string& title, const v1::RecoveryExport& e) {
  int most = 1;
  for (const v1::RecoveryStateSummary& s : e.states())
    most = std::max({most, s.vertices(), s.edges()});
  const double width = kNameWidth + kBarWidth + 90;
  const double strip = e.lattice_positions_size() > 0 ? kCoverageBlock : 0.0;
  const double height = kTop + kRow * e.states_size() + 20 + strip;
  XmlWriter svg;
  Attrs root = SvgRootAttrs(width, height);
  root.push_back({"class", "recovery-map picture"});
  svg.Open("svg", root);
  svg.Leaf("title", {}, title);
  svg.Empty("rect", {{"width", Num(width)}, {"height", Num(height)}, {"fill", "#ffffff"}});
  svg.Leaf("text", {{"x", "12"}, {"y", "20"}, {"font-size", "15"}, {"font-weight", "bold"}}, title);
  svg.Leaf("text", {{"x", "12"}, {"y", "38"}, {"font-size", "11"}},
           "robot " + e.robot() + " on " + e.surface() + ", lattice step " +
               Num(e.lattice_step(), 3) + " m, seed " + std::to_string(e.seed()) + ": " +
               std::to_string(e.num_vertices()) + " vertices, " + std::to_string(e.num_edges()) +
               " edges in " + std::to_string(e.states_size()) + " contact states");
  svg.Leaf("text", {{"x", "12"}, {"y", "53"}, {"font-size", "10"}, {"fill", "#555555"}},
           "build limits: " + Limits(e));
  svg.Empty("rect", {{"x", Num(kNameWidth)},
                     {"y", "60"},
                     {"width", "10"},
                     {"height", "8"},
                     {"fill", kVertexColour}});
  svg.Leaf("text", {{"x", Num(kNameWidth + 14)}, {"y", "68"}, {"font-size", "10"}}, "vertices");
  svg.Empty("rect", {{"x", Num(kNameWidth + 80)},
                     {"y", "60"},
                     {"width", "10"},
                     {"height", "8"},
                     {"fill", kEdgeColour}});
  svg.Leaf("text", {{"x", Num(kNameWidth + 94)}, {"y", "68"}, {"font-size", "10"}},
           "edges leaving the state");
  for (int i = 0; i < e.states_size(); ++i) {
    const v1::RecoveryStateSummary& s = e.states(i);
    const double y = kTop + kRow * i;
    svg.Open("g", {{"class", "state"},
                   {"data-state", s.state()},
                   {"data-vertices", std::to_string(s.vertices())},
                   {"data-edges", std::to_string(s.edges())}});
    svg.Leaf("text",
             {{"x", Num(kNameWidth - 6)},
              {"y", Num(y + 14)},
              {"font-size", "10"},
              {"text-anchor", "end"}},
             s.state());
    const double v = kBarWidth * s.vertices() / most;
    const double ed = kBarWidth * s.edges() / most;
    svg.Empty("rect", {{"x", Num(kNameWidth)},
                       {"y", Num(y + 2)},
                       {"width", Num(v)},
                       {"height", "8"},
                       {"fill", kVertexColour}});
    svg.Empty("rect", {{"x", Num(kNameWidth)},
                       {"y", Num(y + 11)},
                       {"width", Num(ed)},
                       {"height", "8"},
                       {"fill", kEdgeColour}});
    svg.Leaf("text",
             {{"x", Num(kNameWidth + std::max(v, ed) + 4)},
              {"y", Num(y + 14)},
              {"font-size", "9"},
              {"fill", "#333333"}},
             std::to_string(s.vertices()) + " / " + std::to_string(s.edges()));
    svg.Close();
  }
  CoverageStrip(svg, e, kTop + kRow * e.states_size() + 10);
  return svg.Finish();
}

std::string RecoveryMapSvg(const std::string& title, const v1::RecoveryExport& e) {
  return std::string(kXmlDeclaration) + RecoveryMapSvgElement(title, e);
}

std::string RecoveryMapHtml(const std::string& title, const v1::RecoveryExport& e) {
  XmlWriter body;
  body.Leaf("h1", {}, title);
  body.Leaf("p", {},
            "A recovery map keeps its poses in the server; this is its summary per contact "
            "state, and where its contacts rest along the ground. Plans on it are drawn with "
            "foothold plan --svg/--html.");
  body.Raw(RecoveryMapSvgElement(title, e));
  body.Open("table", {{"class", "info"}});
  body.Open("tr");
  for (const char* h : {"contact state", "vertices", "edges"}) body.Leaf("th", {}, h);
  body.Close();
  for (const v1::RecoveryStateSummary& s : e.states()) {
    body.Open("tr");
    body.Leaf("td", {}, s.state());
    body.Leaf("td", {}, std::to_string(s.vertices()));
    body.Leaf("td", {}, std::to_string(s.edges()));
    body.Close();
  }
  body.Close();
  return HtmlPage(title, body.Finish(), "");
}

}  // namespace foothold::render
