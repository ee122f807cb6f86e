#include "recovery_figure.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "recovery_failure.h"
#include "stick_figure.h"

namespace foothold::render {
namespace {

constexpr int kColumns = 6;
constexpr double kPanelWidth = 190;
constexpr double kLabelHeight = 52;
constexpr double kGap = 10;
constexpr double kMargin = 16;
constexpr double kHeaderHeight = 58;
// A state name wraps at '+' to lines of at most this many characters.
constexpr std::size_t kLabelChars = 30;

std::vector<std::string> WrapState(const std::string& state) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= state.size()) {
    std::size_t plus = state.find('+', start);
    const std::string part =
        state.substr(start, plus == std::string::npos ? std::string::npos : plus - start + 1);
    if (!line.empty() && line.size() + part.size() > kLabelChars) {
      lines.push_back(line);
      line.clear();
    }
    line += part;
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string JoinIndices(const std::vector<int>& v) {
  std::string s;
  for (int i : v) s += (s.empty() ? "" : " ") + std::to_string(i);
  return s;
}

}  // namespace

std::vector<int> KeyFrames(const v1::RecoveryPlan& plan, int max_frames) {
  const int n = plan.waypoints_size();
  if (n == 0) return {};
  std::set<int> keep = {0, n - 1};
  for (int i = 1; i < n; ++i) {
    if (plan.waypoints(i).state() != plan.waypoints(i - 1).state()) keep.insert(i);
  }
  while (static_cast<int>(keep.size()) < max_frames) {
    int best_a = -1, best_gap = 1;
    for (auto it = keep.begin(); std::next(it) != keep.end(); ++it) {
      const int gap = *std::next(it) - *it;
      if (gap > best_gap) {
        best_gap = gap;
        best_a = *it;
      }
    }
    if (best_a < 0) break;  // every waypoint is drawn
    keep.insert(best_a + best_gap / 2);
  }
  return {keep.begin(), keep.end()};
}

Box PlanBounds(const v1::RecoveryPlan& plan) {
  Box b;
  for (const v1::RecoveryWaypoint& w : plan.waypoints()) b.Add(WaypointBounds(w));
  if (b.empty) b.Add(Point{0, 0});
  return b.Padded(0.15);
}

std::string RatioLabel(const v1::RecoveryWaypoint& w, const v1::RecoveryPlan& plan) {
  // No joint is "the most loaded" of a pose that needs no torque at all.
  const std::string joint = w.torque_ratio() > 0.005 ? PeakJoint(w, plan) : "";
  return "\xcf\x84/limit " + Num(w.torque_ratio(), 2) + (joint.empty() ? "" : " (" + joint + ")");
}

// The line under the title: what the plan does and which waypoints are drawn, or why none.
std::string StripSummary(const v1::RecoveryPlan& plan, const std::vector<int>& frames) {
  if (!plan.feasible()) {
    return "infeasible (" + RecoveryFailureName(plan.failure_kind()) + "): " + plan.reason();
  }
  return std::to_string(plan.contact_changes()) + " contact changes, " +
         std::to_string(plan.waypoints_size()) + " waypoints; drawn: " +
         (static_cast<int>(frames.size()) == plan.waypoints_size()
              ? std::string("all")
              : "waypoints " + JoinIndices(frames));
}

// A plan without waypoints: nothing to draw but the ground under the would-be start.
void DrawGroundOnly(XmlWriter& svg, const RecoveryScene& scene, double panel_height) {
  svg.Open("svg", {{"x", Num(kMargin)},
                   {"y", Num(kHeaderHeight)},
                   {"width", Num(kPanelWidth)},
                   {"height", Num(panel_height)}});
  Box around;
  around.Add(Point{-1, -0.3});
  around.Add(Point{1, 1.2});
  Viewport view(around, 0, 0, kPanelWidth, panel_height);
  DrawSurface(svg, view, scene.ground, 5.0);
  svg.Close();
}

// One key frame's panel at (x, y): the robot in waypoint `i` on the ground, one scale for all
// (`world`), and its labels below (waypoint, contact state, torque ratio).
void DrawFramePanel(XmlWriter& svg, const RecoveryScene& scene, const v1::RecoveryPlan& plan,
                    const Box& world, int i, const std::vector<Point>& chain, double x, double y,
                    double panel_height) {
  const v1::RecoveryWaypoint& w = plan.waypoints(i);
  svg.Open("g",
           {{"class", "frame"}, {"data-waypoint", std::to_string(i)}, {"data-state", w.state()}});
  // A nested svg clips its content to the panel.
  svg.Open(
      "svg",
      {{"x", Num(x)}, {"y", Num(y)}, {"width", Num(kPanelWidth)}, {"height", Num(panel_height)}});
  const Viewport view(world, 0, 0, kPanelWidth, panel_height);
  svg.Empty("rect",
            {{"width", Num(kPanelWidth)}, {"height", Num(panel_height)}, {"fill", "#f4f7fb"}});
  DrawSurface(svg, view, scene.ground, world.height() + world.width());
  DrawStickFigure(svg, view, w, chain, {});
  svg.Close();
  svg.Empty("rect", {{"x", Num(x)},
                     {"y", Num(y)},
                     {"width", Num(kPanelWidth)},
                     {"height", Num(panel_height)},
                     {"fill", "none"},
                     {"stroke", "#9aa5b1"}});
  double ty = y + panel_height + 13;
  svg.Leaf("text",
           {{"class", "label"},
            {"x", Num(x + 2)},
            {"y", Num(ty)},
            {"font-size", "11"},
            {"font-weight", "bold"}},
           "#" + std::to_string(i) +
               (i == 0 ? " start" : (i + 1 == plan.waypoints_size() ? " end" : "")));
  for (const std::string& line : WrapState(w.state())) {
    ty += 12;
    svg.Leaf("text", {{"class", "state"}, {"x", Num(x + 2)}, {"y", Num(ty)}, {"font-size", "10"}},
             line);
  }
  svg.Leaf("text",
           {{"class", "ratio"},
            {"x", Num(x + 2)},
            {"y", Num(y + panel_height + kLabelHeight - 2)},
            {"font-size", "10"},
            {"fill", w.torque_ratio() > 0.999 ? "#b00000" : "#333333"}},
           RatioLabel(w, plan));
  svg.Close();
}

absl::StatusOr<std::string> RecoveryStripSvg(const RecoveryScene& scene,
                                             const v1::RecoveryPlan& plan, int max_frames) {
  const std::vector<int> frames = KeyFrames(plan, max_frames);
  std::vector<std::vector<Point>> chains;
  for (int i : frames) {
    absl::StatusOr<std::vector<Point>> chain = ChainPoints(plan.waypoints(i), i, scene.joints);
    if (!chain.ok()) return chain.status();
    chains.push_back(std::move(*chain));
  }
  const Box world = PlanBounds(plan);
  // Panels keep the world's aspect (within reason) so every frame has the same scale.
  const double panel_height = std::clamp(kPanelWidth * world.height() / world.width(), 90.0, 260.0);
  const int columns = std::max(1, std::min(kColumns, static_cast<int>(frames.size())));
  const int rows = frames.empty() ? 1 : (static_cast<int>(frames.size()) + columns - 1) / columns;
  const double cell_height = panel_height + kLabelHeight + kGap;
  const double width = std::max(2 * kMargin + columns * (kPanelWidth + kGap) - kGap, 560.0);
  const double height = kHeaderHeight + rows * cell_height + kMargin;

  XmlWriter svg;
  Attrs root = SvgRootAttrs(width, height);
  root.push_back({"class", "recovery-strip"});
  root.push_back({"data-waypoints", JoinIndices(frames)});
  root.push_back({"data-total-waypoints", std::to_string(plan.waypoints_size())});
  svg.Open("svg", root);
  svg.Leaf("title", {}, scene.title);
  svg.Leaf("desc", {},
           "Recovery plan, " + std::to_string(frames.size()) + " of " +
               std::to_string(plan.waypoints_size()) + " waypoints drawn: " + JoinIndices(frames));
  svg.Empty("rect", {{"width", Num(width)}, {"height", Num(height)}, {"fill", "#ffffff"}});
  svg.Leaf("text", {{"x", Num(kMargin)}, {"y", "22"}, {"font-size", "15"}, {"font-weight", "bold"}},
           scene.title);
  svg.Leaf("text", {{"x", Num(kMargin)}, {"y", "40"}, {"font-size", "11"}, {"fill", "#333333"}},
           StripSummary(plan, frames));
  svg.Leaf("text", {{"x", Num(kMargin)}, {"y", "53"}, {"font-size", "10"}, {"fill", "#666666"}},
           "red dots: contacts of the state; one scale for every frame, y up; label: waypoint, "
           "contact state, peak |torque|/limit");
  if (frames.empty()) DrawGroundOnly(svg, scene, panel_height);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double x = kMargin + static_cast<double>(f % columns) * (kPanelWidth + kGap);
    const double y = kHeaderHeight + static_cast<double>(f / columns) * cell_height;
    DrawFramePanel(svg, scene, plan, world, frames[f], chains[f], x, y, panel_height);
  }
  return std::string(kXmlDeclaration) + svg.Finish();
}

}  // namespace foothold::render
