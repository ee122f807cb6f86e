#include "kstep_figure.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace foothold::render {
namespace {

constexpr double kLegendWidth = 230;
constexpr const char* kPathColour = "#e07b00";
constexpr const char* kStartColour = "#1f4e8c";
// One colour per k (contacts still needed); k past the end shares the last.
// Neighbouring k must be told apart at a glance, so a categorical palette, not a ramp.
constexpr const char* kPalette[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                                    "#66a61e", "#e6ab02", "#a6761d", "#333333"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
constexpr const char* kUnreachableColour = "#8c8c8c";

double PictureHeight(const KStepScene& scene) {
  return kKStepHeader +
         KStepViewport(scene, kKStepWidth).Length(Bounds(scene.surface).Padded(0.3).height()) + 10;
}

void Goal(XmlWriter& svg, const Viewport& view, const KStepScene& scene) {
  DrawGoalDisc(svg, view, scene);
  svg.Leaf("text",
           {{"x", Num(view.X(scene.goal.x))},
            {"y", Num(view.Y(scene.goal.y) + view.Length(scene.goal_radius) + 13)},
            {"font-size", "12"},
            {"text-anchor", "middle"},
            {"fill", kKStepGoalColour}},
           "goal");
}

void Arrow(XmlWriter& svg, const Viewport& view, Point from, Point direction, double metres) {
  const double n = std::hypot(direction.x, direction.y);
  if (n == 0) return;
  const Point to = {from.x + direction.x / n * metres, from.y + direction.y / n * metres};
  svg.Empty("line", {{"class", "direction"},
                     {"x1", Num(view.X(from.x))},
                     {"y1", Num(view.Y(from.y))},
                     {"x2", Num(view.X(to.x))},
                     {"y2", Num(view.Y(to.y))},
                     {"stroke", kStartColour},
                     {"stroke-width", "2"},
                     {"marker-end", "url(#arrow-head)"}});
}

void ArrowHead(XmlWriter& svg) {
  svg.Open("defs");
  svg.Open("marker", {{"id", "arrow-head"},
                      {"markerWidth", "10"},
                      {"markerHeight", "10"},
                      {"refX", "8"},
                      {"refY", "4"},
                      {"orient", "auto"},
                      {"markerUnits", "userSpaceOnUse"}});
  svg.Empty("path", {{"d", "M0,0 L8,4 L0,8 z"}, {"fill", kStartColour}});
  svg.Close();
  svg.Close();
}

void Header(XmlWriter& svg, const std::string& title, const std::string& summary) {
  svg.Leaf("text", {{"x", "12"}, {"y", "20"}, {"font-size", "15"}, {"font-weight", "bold"}}, title);
  svg.Leaf("text", {{"x", "12"}, {"y", "38"}, {"font-size", "11"}, {"fill", "#333333"}}, summary);
}

std::string KLabel(int k, int points) {
  std::string label = "k = " + std::to_string(k);
  if (k == kPaletteSize - 1) label += " or more";
  return label + ": " + std::to_string(points) + " point" + (points == 1 ? "" : "s");
}

}  // namespace

void DrawGoalDisc(XmlWriter& svg, const Viewport& view, const KStepScene& scene) {
  svg.Empty("circle", {{"class", "goal"},
                       {"cx", Num(view.X(scene.goal.x))},
                       {"cy", Num(view.Y(scene.goal.y))},
                       {"r", Num(view.Length(scene.goal_radius))},
                       {"fill", kKStepGoalColour},
                       {"fill-opacity", "0.3"},
                       {"stroke", kKStepGoalColour},
                       {"stroke-width", "2"}});
}

Viewport KStepViewport(const KStepScene& scene, double width, double left, double top) {
  Box world = Bounds(scene.surface);
  world.Add(Point{scene.goal.x - scene.goal_radius, scene.goal.y - scene.goal_radius});
  world.Add(Point{scene.goal.x + scene.goal_radius, scene.goal.y + scene.goal_radius});
  world = world.Padded(0.3);
  const double height = width * world.height() / std::max(world.width(), 1e-6);
  return Viewport(world, left, top, width, height);
}

std::vector<std::optional<int>> PointKNumbers(const v1::KStepExport& e) {
  std::vector<std::optional<int>> k(e.points_size());
  for (const v1::KStepTrajectory& t : e.trajectories()) {
    if (!t.has_k() || t.from() < 0 || t.from() >= e.points_size()) continue;
    std::optional<int>& best = k[t.from()];
    if (!best || t.k() < *best) best = t.k();
  }
  return k;
}

std::string KStepPlanSvgElement(const KStepScene& scene, const v1::KStepPlan& plan, Point direction,
                                bool robot_marker) {
  const Viewport view = KStepViewport(scene, kKStepWidth, 0, kKStepHeader);
  XmlWriter svg;
  Attrs root = SvgRootAttrs(kKStepWidth, PictureHeight(scene));
  root.push_back({"class", "kstep-plan picture"});
  svg.Open("svg", root);
  svg.Leaf("title", {}, scene.title);
  ArrowHead(svg);
  svg.Empty(
      "rect",
      {{"width", Num(kKStepWidth)}, {"height", Num(PictureHeight(scene))}, {"fill", "#ffffff"}});
  const std::string summary = plan.feasible()
                                  ? std::to_string(plan.contacts()) + " contact" +
                                        (plan.contacts() == 1 ? "" : "s") + ", path length " +
                                        Num(plan.length(), 2) + " m; numbered dots are the bounces"
                                  : "infeasible: " + plan.reason();
  Header(svg, scene.title, summary);
  DrawSurface(svg, view, scene.surface, 1.0);
  Goal(svg, view, scene);
  if (plan.points_size() == 0) return svg.Finish();
  std::vector<Point> path;
  for (const v1::Vec2& p : plan.points()) path.push_back({p.x(), p.y()});
  if (plan.feasible() && path.size() >= 2) {
    svg.Empty("polyline", {{"class", "path"},
                           {"points", view.Points(path)},
                           {"fill", "none"},
                           {"stroke", kPathColour},
                           {"stroke-width", "2.5"},
                           {"stroke-linejoin", "round"}});
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      svg.Empty("circle", {{"class", "bounce"},
                           {"cx", Num(view.X(path[i].x))},
                           {"cy", Num(view.Y(path[i].y))},
                           {"r", "9"},
                           {"fill", "#ffffff"},
                           {"stroke", kPathColour},
                           {"stroke-width", "2"}});
      svg.Leaf("text",
               {{"x", Num(view.X(path[i].x))},
                {"y", Num(view.Y(path[i].y) + 4)},
                {"font-size", "11"},
                {"font-weight", "bold"},
                {"text-anchor", "middle"}},
               std::to_string(i));
    }
    svg.Empty("circle", {{"class", "entry"},
                         {"cx", Num(view.X(path.back().x))},
                         {"cy", Num(view.Y(path.back().y))},
                         {"r", "4"},
                         {"fill", kKStepGoalColour}});
  }
  Arrow(svg, view, path[0], direction, 0.6);
  svg.Empty("circle", {{"class", "start"},
                       {"cx", Num(view.X(path[0].x))},
                       {"cy", Num(view.Y(path[0].y))},
                       {"r", "6"},
                       {"fill", kStartColour}});
  // The label sits on the side away from the direction arrow.
  const double dn = std::max(std::hypot(direction.x, direction.y), 1e-12);
  svg.Leaf("text",
           {{"x", Num(view.X(path[0].x) - 16 * direction.x / dn)},
            {"y", Num(view.Y(path[0].y) + 16 * direction.y / dn + 4)},
            {"font-size", "12"},
            {"fill", kStartColour},
            {"text-anchor", direction.x > 0 ? "end" : "start"}},
           "start");
  if (robot_marker) {
    svg.Empty("circle", {{"id", "robot"},
                         {"cx", Num(view.X(path[0].x))},
                         {"cy", Num(view.Y(path[0].y))},
                         {"r", "7"},
                         {"fill", "#7b2cbf"},
                         {"stroke", "#ffffff"},
                         {"stroke-width", "2"}});
  }
  return svg.Finish();
}

std::string KStepMapSvgElement(const KStepScene& scene, const v1::KStepExport& e) {
  const Viewport view = KStepViewport(scene, kKStepWidth, 0, kKStepHeader);
  const double width = kKStepWidth + kLegendWidth;
  const std::vector<std::optional<int>> k = PointKNumbers(e);
  std::map<int, int> count;  // -1: unreachable
  for (const std::optional<int>& v : k) ++count[v ? *v : -1];
  const double legend_height = 120 + 18.0 * static_cast<double>(count.size());
  const double height = std::max(PictureHeight(scene), kKStepHeader + legend_height);

  XmlWriter svg;
  Attrs root = SvgRootAttrs(width, height);
  root.push_back({"class", "kstep-map picture"});
  root.push_back({"data-points", std::to_string(e.points_size())});
  svg.Open("svg", root);
  svg.Leaf("title", {}, scene.title);
  svg.Empty("rect", {{"width", Num(width)}, {"height", Num(height)}, {"fill", "#ffffff"}});
  Header(svg, scene.title,
         std::to_string(e.points_size()) + " surface points (ds " + Num(e.params().ds(), 3) +
             " m), " + std::to_string(e.trajectories_size()) +
             " trajectories; colour: contacts still needed after leaving the point");
  DrawSurface(svg, view, scene.surface, 1.0);
  Goal(svg, view, scene);
  for (int i = 0; i < e.points_size(); ++i) {
    const v1::KStepPoint& p = e.points(i);
    const char* colour = k[i] ? kPalette[std::min(*k[i], kPaletteSize - 1)] : kUnreachableColour;
    Attrs a = {{"class", "point"},
               {"data-k", k[i] ? std::to_string(*k[i]) : "none"},
               {"cx", Num(view.X(p.x()))},
               {"cy", Num(view.Y(p.y()))},
               {"r", "4.5"},
               {"fill", k[i] ? colour : "#ffffff"},
               {"stroke", k[i] ? "#333333" : colour},
               {"stroke-width", "0.8"}};
    svg.Empty("circle", a);
  }
  // The legend, right of the room.
  const double lx = kKStepWidth + 10;
  double ly = kKStepHeader + 10;
  svg.Leaf("text", {{"x", Num(lx)}, {"y", Num(ly)}, {"font-size", "12"}, {"font-weight", "bold"}},
           "k-step number");
  for (const auto& [kk, n] : count) {
    ly += 18;
    const char* colour = kk >= 0 ? kPalette[std::min(kk, kPaletteSize - 1)] : kUnreachableColour;
    svg.Empty("circle", {{"cx", Num(lx + 6)},
                         {"cy", Num(ly - 4)},
                         {"r", "5"},
                         {"fill", kk >= 0 ? colour : "#ffffff"},
                         {"stroke", kk >= 0 ? "#333333" : colour}});
    svg.Leaf("text",
             {{"class", "legend"}, {"x", Num(lx + 16)}, {"y", Num(ly)}, {"font-size", "10"}},
             kk >= 0 ? KLabel(std::min(kk, kPaletteSize - 1), n)
                     : "cannot reach the goal: " + std::to_string(n));
  }
  for (const char* line : {"k: contacts still needed after", "leaving the point (its best",
                           "departure); 0: flies straight", "into the goal"}) {
    ly += 13;
    svg.Leaf("text", {{"x", Num(lx)}, {"y", Num(ly + 6)}, {"font-size", "10"}, {"fill", "#555555"}},
             line);
  }
  ly += 26;
  svg.Leaf(
      "text", {{"x", Num(lx)}, {"y", Num(ly)}, {"font-size", "10"}, {"fill", "#555555"}},
      "theta max " + (e.params().has_theta_max_deg() ? Num(e.params().theta_max_deg(), 1) + " deg"
                                                     : std::string("per loop")));
  return svg.Finish();
}

std::string KStepPlanSvg(const KStepScene& scene, const v1::KStepPlan& plan, Point direction) {
  return std::string(kXmlDeclaration) + KStepPlanSvgElement(scene, plan, direction);
}

std::string KStepMapSvg(const KStepScene& scene, const v1::KStepExport& e) {
  return std::string(kXmlDeclaration) + KStepMapSvgElement(scene, e);
}

}  // namespace foothold::render
