#include "recovery_player.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "html_page.h"
#include "recovery_failure.h"
#include "stick_figure.h"

namespace foothold::render {
namespace {

using nlohmann::json;

constexpr double kWidth = 760;
// The longest force arrow, metres (forces are scaled to the plan's largest).
constexpr double kLongestArrow = 0.3;

constexpr std::string_view kScript = R"(
const frames = document.querySelectorAll('svg.player g.frame');
const slider = document.getElementById('slider');
const counter = document.getElementById('counter');
const info = document.getElementById('info');
let current = 0;

function cell(row, tag, text, cls) {
  const c = document.createElement(tag);
  c.textContent = text;
  if (cls) c.className = cls;
  row.appendChild(c);
}

function table(head, rows) {
  const t = document.createElement('table');
  const h = document.createElement('tr');
  for (const name of head) cell(h, 'th', name);
  t.appendChild(h);
  for (const r of rows) {
    const tr = document.createElement('tr');
    for (const v of r.cells) cell(tr, 'td', v, r.cls);
    t.appendChild(tr);
  }
  return t;
}

function describe(i) {
  const w = PLAN.waypoints[i];
  info.replaceChildren();
  const state = document.createElement('div');
  state.textContent = 'contact state: ' + w.state + '  \u2014  peak |torque|/limit ' +
      w.ratio.toFixed(3) + (w.peak ? ' (' + w.peak + ')' : '');
  info.appendChild(state);
  const torques = [];
  for (const j of PLAN.joints) {
    const tau = w.tau[j];
    const limit = PLAN.limits[j];
    if (tau === undefined) continue;
    const ratio = limit ? Math.abs(tau) / limit : 0;
    torques.push({cells: [j, tau.toFixed(2), limit ? limit.toFixed(1) : '-', ratio.toFixed(3)],
                  cls: ratio > 0.999 ? 'hot' : ''});
  }
  info.appendChild(table(['joint', 'torque Nm', 'limit Nm', '|torque|/limit'], torques));
  const forces = [];
  for (const c of w.contacts) {
    const f = w.forces[c];
    if (!f) continue;
    forces.push({cells: [c, f[0].toFixed(1), f[1].toFixed(1)], cls: ''});
  }
  info.appendChild(table(['contact', 'force x N', 'force z N'], forces));
}

const simframes = document.querySelectorAll('svg.player g.simframe');
function show(i) {
  frames[current].setAttribute('display', 'none');
  if (simframes.length) simframes[current].setAttribute('display', 'none');
  current = i;
  frames[current].removeAttribute('display');
  if (simframes.length) simframes[current].removeAttribute('display');
  slider.value = String(i);
  counter.textContent = 'waypoint ' + i + ' of ' + (frames.length - 1);
  describe(i);
}

playerControls(frames.length - 1, 40);
show(0);
)";

double LargestForce(const v1::RecoveryPlan& plan) {
  double largest = 0;
  for (const v1::RecoveryWaypoint& w : plan.waypoints()) {
    for (const auto& [name, f] : w.forces()) largest = std::max(largest, std::hypot(f.x(), f.y()));
  }
  return largest;
}

json WaypointData(const v1::RecoveryWaypoint& w, const v1::RecoveryPlan& plan) {
  json tau = json::object();
  for (const auto& [joint, t] : w.tau()) tau[joint] = t;
  json forces = json::object();
  for (const auto& [contact, f] : w.forces()) forces[contact] = {f.x(), f.y()};
  return {{"state", w.state()},
          {"contacts", std::vector<std::string>(w.contacts().begin(), w.contacts().end())},
          {"ratio", w.torque_ratio()},
          {"peak", PeakJoint(w, plan)},
          {"tau", tau},
          {"forces", forces}};
}

// The simulated robot when the replay reached each waypoint: a waypoint-shaped stand-in (its
// named points, no contacts or forces) of the sample nearest that time. Empty without a
// simulation.
std::vector<v1::RecoveryWaypoint> SimulatedAtWaypoints(const v1::RecoveryPlan& plan) {
  std::vector<v1::RecoveryWaypoint> out;
  const v1::Simulation& sim = plan.simulation();
  if (!plan.has_simulation() || sim.samples_size() == 0 ||
      sim.waypoint_times_size() != plan.waypoints_size()) {
    return out;
  }
  for (double t : sim.waypoint_times()) {
    const auto nearest =
        std::min_element(sim.samples().begin(), sim.samples().end(),
                         [t](const v1::SimulatedSample& a, const v1::SimulatedSample& b) {
                           return std::abs(a.time() - t) < std::abs(b.time() - t);
                         });
    v1::RecoveryWaypoint w;
    *w.mutable_points() = nearest->points();
    out.push_back(std::move(w));
  }
  return out;
}

// Every waypoint's chain of points (the same order as scene.joints).
absl::StatusOr<std::vector<std::vector<Point>>> Chains(
    const std::vector<v1::RecoveryWaypoint>& waypoints, const RecoveryScene& scene) {
  std::vector<std::vector<Point>> chains;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    absl::StatusOr<std::vector<Point>> chain =
        ChainPoints(waypoints[i], static_cast<int>(i), scene.joints);
    if (!chain.ok()) return chain.status();
    chains.push_back(std::move(*chain));
  }
  return chains;
}

std::string PlayerSummary(const v1::RecoveryPlan& plan, double largest_force) {
  if (!plan.feasible()) {
    return "infeasible (" + RecoveryFailureName(plan.failure_kind()) + "): " + plan.reason();
  }
  return std::to_string(plan.contact_changes()) + " contact changes, " +
         std::to_string(plan.waypoints_size()) + " waypoints, every one animated. Red: " +
         "contacts of the state; green arrows: contact forces (longest " + Num(largest_force, 0) +
         " N).";
}

void DrawControls(XmlWriter& body, int waypoints) {
  body.Open("div", {{"class", "controls"}});
  body.Leaf("button", {{"id", "play"}, {"type", "button"}}, "play");
  body.Empty("input", {{"id", "slider"},
                       {"type", "range"},
                       {"min", "0"},
                       {"max", std::to_string(waypoints - 1)},
                       {"step", "1"},
                       {"value", "0"}});
  body.Leaf("span", {{"id", "counter"}}, "waypoint 0");
  body.Close();
}

// One group per pose, all but the first hidden (the script shows one at a time).
void DrawFrames(XmlWriter& svg, const Viewport& view, const char* cls,
                const std::vector<v1::RecoveryWaypoint>& poses,
                const std::vector<std::vector<Point>>& chains, const StickStyle& style) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Attrs frame = {{"class", cls}, {"data-waypoint", std::to_string(i)}};
    if (std::string_view(cls) == "frame") frame.push_back({"data-state", poses[i].state()});
    if (i > 0) frame.push_back({"display", "none"});
    svg.Open("g", frame);
    DrawStickFigure(svg, view, poses[i], chains[i], style);
    svg.Close();
  }
}

void DrawForceArrowHead(XmlWriter& svg) {
  svg.Open("defs");
  svg.Open("marker", {{"id", "force-head"},
                      {"markerWidth", "8"},
                      {"markerHeight", "8"},
                      {"refX", "6"},
                      {"refY", "3"},
                      {"orient", "auto"},
                      {"markerUnits", "userSpaceOnUse"}});
  svg.Empty("path", {{"d", "M0,0 L6,3 L0,6 z"}, {"fill", "#2a8f3a"}});
  svg.Close();
  svg.Close();
}

// What the script shows beside a waypoint: its torques against the limits, its forces.
std::string PlanScript(const RecoveryScene& scene, const v1::RecoveryPlan& plan) {
  json data;
  data["joints"] = scene.joints;
  data["limits"] = json::object();
  for (const auto& [joint, limit] : plan.torque_limits()) data["limits"][joint] = limit;
  data["waypoints"] = json::array();
  for (const v1::RecoveryWaypoint& w : plan.waypoints()) {
    data["waypoints"].push_back(WaypointData(w, plan));
  }
  return "const PLAN = " + ScriptJson(data) + ";\n" + std::string(kPlayerControlsScript) +
         std::string(kScript);
}

}  // namespace

absl::StatusOr<std::string> RecoveryPlayerHtml(const RecoveryScene& scene,
                                               const v1::RecoveryPlan& plan) {
  const std::vector<v1::RecoveryWaypoint> planned(plan.waypoints().begin(), plan.waypoints().end());
  absl::StatusOr<std::vector<std::vector<Point>>> chains = Chains(planned, scene);
  if (!chains.ok()) return chains.status();
  const std::vector<v1::RecoveryWaypoint> simulated = SimulatedAtWaypoints(plan);
  absl::StatusOr<std::vector<std::vector<Point>>> simulated_chains = Chains(simulated, scene);
  if (!simulated_chains.ok()) return simulated_chains.status();
  Box world = PlanBounds(plan);
  for (const v1::RecoveryWaypoint& w : simulated) world.Add(WaypointBounds(w).Padded(0.1));
  const double height = std::clamp(kWidth * world.height() / world.width(), 260.0, 520.0);
  const Viewport view(world, 0, 0, kWidth, height);
  const double largest = LargestForce(plan);
  StickStyle style{
      .line_px = 4, .contact_px = 5, .force_scale = largest > 0 ? kLongestArrow / largest : 0};

  XmlWriter body;
  body.Leaf("h1", {}, scene.title);
  body.Leaf("p", {{"class", "summary"}}, PlayerSummary(plan, largest));
  if (!simulated.empty()) {
    body.Leaf("p", {{"class", "simulation"}},
              "Orange: the robot replayed in MuJoCo when the replay reached the waypoint: " +
                  plan.simulation().summary());
  }
  if (!plan.feasible() || plan.waypoints_size() == 0) {
    return HtmlPage(scene.title, body.Finish(), "");
  }
  DrawControls(body, plan.waypoints_size());
  XmlWriter svg;
  Attrs root = SvgRootAttrs(kWidth, height);
  root.push_back({"class", "player picture"});
  svg.Open("svg", root);
  DrawForceArrowHead(svg);
  svg.Empty("rect", {{"width", Num(kWidth)}, {"height", Num(height)}, {"fill", "#f4f7fb"}});
  DrawSurface(svg, view, scene.ground, world.height() + world.width());
  DrawFrames(svg, view, "frame", planned, *chains, style);
  StickStyle replayed = style;
  replayed.colour = "#e07b00";
  replayed.line_px = 2.5;
  DrawFrames(svg, view, "simframe", simulated, *simulated_chains, replayed);
  body.Raw(svg.Finish());
  body.Leaf("div", {{"id", "info"}, {"class", "info"}}, "");
  return HtmlPage(scene.title, body.Finish(), PlanScript(scene, plan));
}

}  // namespace foothold::render
