#include "kstep_gravity_figure.h"

#include <cmath>

#include "html_page.h"
#include "surface_shape.h"

namespace foothold::render {
namespace {

using nlohmann::json;

constexpr int kSamplesPerFlight = 48;
constexpr const char* kPathColour = "#e07b00";
constexpr const char* kStartColour = "#1f4e8c";

double Height(const KStepScene& scene) {
  return kKStepHeader +
         KStepViewport(scene, kKStepWidth).Length(Bounds(scene.surface).Padded(0.3).height()) + 10;
}

std::string Summary(const v1::KStepGravityPlan& plan) {
  if (!plan.feasible()) return "infeasible: " + plan.reason();
  return std::to_string(plan.contacts()) + " contact" + (plan.contacts() == 1 ? "" : "s") +
         ", flight time " + Num(plan.time(), 3) + " s, gravity (" + Num(plan.gravity().x(), 2) +
         ", " + Num(plan.gravity().y(), 2) + ") m/s²; numbered dots are the bounces (speed after)";
}

void Bounce(XmlWriter& svg, const Viewport& view, const v1::BallisticFlight& next, int number) {
  const double x = view.X(next.from().x()), y = view.Y(next.from().y());
  const double speed = std::hypot(next.launch_velocity().x(), next.launch_velocity().y());
  svg.Empty("circle", {{"class", "bounce"},
                       {"cx", Num(x)},
                       {"cy", Num(y)},
                       {"r", "9"},
                       {"fill", "#ffffff"},
                       {"stroke", kPathColour},
                       {"stroke-width", "2"},
                       {"data-speed", Num(speed, 3)}});
  svg.Leaf("text",
           {{"x", Num(x)},
            {"y", Num(y + 4)},
            {"font-size", "11"},
            {"font-weight", "bold"},
            {"text-anchor", "middle"}},
           std::to_string(number));
  svg.Leaf("text",
           {{"x", Num(x + 12)}, {"y", Num(y - 10)}, {"font-size", "10"}, {"fill", "#555555"}},
           Num(speed, 2) + " m/s");
}

}  // namespace

std::vector<Point> FlightSamples(const v1::BallisticFlight& f, const v1::Vec2& g, int samples) {
  std::vector<Point> out;
  for (int i = 0; i <= samples; ++i) {
    const double t = f.duration() * i / samples;
    out.push_back({f.from().x() + f.launch_velocity().x() * t + 0.5 * g.x() * t * t,
                   f.from().y() + f.launch_velocity().y() * t + 0.5 * g.y() * t * t});
  }
  return out;
}

std::string GravityPlanSvgElement(const KStepScene& scene, const v1::KStepGravityPlan& plan,
                                  Point start, Point velocity, bool robot_marker) {
  const Viewport view = KStepViewport(scene, kKStepWidth, 0, kKStepHeader);
  XmlWriter svg;
  Attrs root = SvgRootAttrs(kKStepWidth, Height(scene));
  root.push_back({"class", "kstep-gravity-plan picture"});
  root.push_back({"data-flights", std::to_string(plan.flights_size())});
  svg.Open("svg", root);
  svg.Leaf("title", {}, scene.title);
  svg.Empty("rect",
            {{"width", Num(kKStepWidth)}, {"height", Num(Height(scene))}, {"fill", "#ffffff"}});
  svg.Leaf("text", {{"x", "12"}, {"y", "20"}, {"font-size", "15"}, {"font-weight", "bold"}},
           scene.title);
  svg.Leaf("text", {{"x", "12"}, {"y", "38"}, {"font-size", "11"}, {"fill", "#333333"}},
           Summary(plan));
  DrawSurface(svg, view, scene.surface, 1.0);
  DrawGoalDisc(svg, view, scene);
  if (plan.feasible()) {
    for (const v1::BallisticFlight& f : plan.flights()) {
      svg.Empty("polyline",
                {{"class", "flight"},
                 {"points", view.Points(FlightSamples(f, plan.gravity(), kSamplesPerFlight))},
                 {"fill", "none"},
                 {"stroke", kPathColour},
                 {"stroke-width", "2.5"}});
    }
    for (int i = 1; i < plan.flights_size(); ++i) Bounce(svg, view, plan.flights(i), i);
    const v1::Vec2& end = plan.flights(plan.flights_size() - 1).to();
    svg.Empty("circle", {{"class", "entry"},
                         {"cx", Num(view.X(end.x()))},
                         {"cy", Num(view.Y(end.y()))},
                         {"r", "4"},
                         {"fill", kKStepGoalColour}});
  }
  // The start velocity as a line a tenth of a second long (at least 0.3 m).
  const double speed = std::max(std::hypot(velocity.x, velocity.y), 1e-12);
  const double scale = std::max(0.1, 0.3 / speed);
  svg.Empty("line", {{"class", "velocity"},
                     {"x1", Num(view.X(start.x))},
                     {"y1", Num(view.Y(start.y))},
                     {"x2", Num(view.X(start.x + velocity.x * scale))},
                     {"y2", Num(view.Y(start.y + velocity.y * scale))},
                     {"stroke", kStartColour},
                     {"stroke-width", "2"}});
  svg.Empty("circle", {{"class", "start"},
                       {"cx", Num(view.X(start.x))},
                       {"cy", Num(view.Y(start.y))},
                       {"r", "6"},
                       {"fill", kStartColour}});
  svg.Leaf("text",
           {{"x", Num(view.X(start.x) + 8)},
            {"y", Num(view.Y(start.y) + 16)},
            {"font-size", "12"},
            {"fill", kStartColour}},
           "start " + Num(speed, 2) + " m/s");
  if (robot_marker) {
    svg.Empty("circle", {{"id", "robot"},
                         {"cx", Num(view.X(start.x))},
                         {"cy", Num(view.Y(start.y))},
                         {"r", "7"},
                         {"fill", "#7b2cbf"},
                         {"stroke", "#ffffff"},
                         {"stroke-width", "2"}});
  }
  return svg.Finish();
}

std::string GravityPlanSvg(const KStepScene& scene, const v1::KStepGravityPlan& plan, Point start,
                           Point velocity) {
  return std::string(kXmlDeclaration) + GravityPlanSvgElement(scene, plan, start, velocity);
}

namespace {

constexpr std::string_view kScript = R"(
const robot = document.getElementById('robot');
const slider = document.getElementById('slider');
const info = document.getElementById('info');
const last = PATH.t.length - 1;
function show(i) {
  slider.value = String(i);
  robot.setAttribute('cx', String(PATH.px[i][0]));
  robot.setAttribute('cy', String(PATH.px[i][1]));
  info.textContent = 't = ' + PATH.t[i].toFixed(3) + ' s of ' + PATH.t[last].toFixed(3) +
      ' s, ' + PATH.contacts[i] + ' of ' + PATH.total + ' contacts made' +
      (i === last ? ', in the goal' : '');
}
playerControls(last, 1000 * PATH.dt);
show(0);
)";

}  // namespace

std::string GravityPlanHtml(const KStepScene& scene, const v1::KStepGravityPlan& plan, Point start,
                            Point velocity) {
  XmlWriter body;
  body.Leaf("h1", {}, scene.title);
  const bool animate = plan.feasible() && plan.flights_size() > 0 && plan.time() > 0;
  json px = json::array(), t = json::array(), contacts = json::array();
  const Viewport view = KStepViewport(scene, kKStepWidth, 0, kKStepHeader);
  const double dt = animate ? plan.time() / 400.0 : 0.0;  // 400 frames at the plan's timing
  if (animate) {
    double t0 = 0.0;
    for (int i = 0; i < plan.flights_size(); ++i) {
      const v1::BallisticFlight& f = plan.flights(i);
      const int samples = std::max(1, static_cast<int>(std::ceil(f.duration() / dt)));
      const std::vector<Point> pts = FlightSamples(f, plan.gravity(), samples);
      for (int s = (i == 0 ? 0 : 1); s <= samples; ++s) {
        px.push_back({view.X(pts[s].x), view.Y(pts[s].y)});
        t.push_back(t0 + f.duration() * s / samples);
        contacts.push_back(s == samples && i + 1 < plan.flights_size() ? i + 1 : i);
      }
      t0 += f.duration();
    }
    body.Open("div", {{"class", "controls"}});
    body.Leaf("button", {{"id", "play"}, {"type", "button"}}, "play");
    body.Leaf("label", {{"for", "slider"}}, "time along the plan");
    body.Empty("input", {{"id", "slider"},
                         {"type", "range"},
                         {"min", "0"},
                         {"max", std::to_string(px.size() - 1)},
                         {"step", "1"},
                         {"value", "0"}});
    body.Close();
  }
  body.Raw(GravityPlanSvgElement(scene, plan, start, velocity, animate));
  body.Leaf("div", {{"id", "info"}, {"class", "info"}},
            animate ? "" : "infeasible: " + plan.reason());
  if (!animate) return HtmlPage(scene.title, body.Finish(), "");
  const json path = {
      {"px", px}, {"t", t}, {"contacts", contacts}, {"total", plan.contacts()}, {"dt", dt}};
  return HtmlPage(scene.title, body.Finish(),
                  "const PATH = " + ScriptJson(path) + ";\n" + std::string(kPlayerControlsScript) +
                      std::string(kScript));
}

}  // namespace foothold::render
