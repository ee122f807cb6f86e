#include "recovery_player.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "html_page.h"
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
const play = document.getElementById('play');
const counter = document.getElementById('counter');
const info = document.getElementById('info');
let current = 0;
let timer = null;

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

function stop() {
  clearInterval(timer);
  timer = null;
  play.textContent = 'play';
}

slider.addEventListener('input', () => { stop(); show(Number(slider.value)); });
play.addEventListener('click', () => {
  if (timer !== null) { stop(); return; }
  if (current === frames.length - 1) show(0);
  play.textContent = 'pause';
  timer = setInterval(() => {
    if (current + 1 >= frames.length) { stop(); return; }
    show(current + 1);
  }, 40);
});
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

}  // namespace

absl::StatusOr<std::string> RecoveryPlayerHtml(const RecoveryScene& scene,
                                               const v1::RecoveryPlan& plan) {
  std::vector<std::vector<Point>> chains;
  for (int i = 0; i < plan.waypoints_size(); ++i) {
    absl::StatusOr<std::vector<Point>> chain = ChainPoints(plan.waypoints(i), i, scene.joints);
    if (!chain.ok()) return chain.status();
    chains.push_back(std::move(*chain));
  }
  const std::vector<v1::RecoveryWaypoint> simulated = SimulatedAtWaypoints(plan);
  std::vector<std::vector<Point>> simulated_chains;
  Box world = PlanBounds(plan);
  for (std::size_t i = 0; i < simulated.size(); ++i) {
    absl::StatusOr<std::vector<Point>> chain =
        ChainPoints(simulated[i], static_cast<int>(i), scene.joints);
    if (!chain.ok()) return chain.status();
    simulated_chains.push_back(std::move(*chain));
    Box b = WaypointBounds(simulated[i]).Padded(0.1);
    world.Add(b);
  }
  const double height = std::clamp(kWidth * world.height() / world.width(), 260.0, 520.0);
  const Viewport view(world, 0, 0, kWidth, height);
  const double largest = LargestForce(plan);
  StickStyle style{
      .line_px = 4, .contact_px = 5, .force_scale = largest > 0 ? kLongestArrow / largest : 0};

  XmlWriter body;
  body.Leaf("h1", {}, scene.title);
  std::string summary = plan.feasible()
                            ? std::to_string(plan.contact_changes()) + " contact changes, " +
                                  std::to_string(plan.waypoints_size()) +
                                  " waypoints, every one animated. Red: " +
                                  "contacts of the state; green arrows: contact forces (longest " +
                                  Num(largest, 0) + " N)."
                            : "infeasible (" + plan.failure() + "): " + plan.reason();
  body.Leaf("p", {{"class", "summary"}}, summary);
  if (!simulated.empty()) {
    body.Leaf("p", {{"class", "simulation"}},
              "Orange: the robot replayed in MuJoCo when the replay reached the waypoint: " +
                  plan.simulation().summary());
  }
  if (!plan.feasible() || plan.waypoints_size() == 0) {
    return HtmlPage(scene.title, body.Finish(), "");
  }
  body.Open("div", {{"class", "controls"}});
  body.Leaf("button", {{"id", "play"}, {"type", "button"}}, "play");
  body.Empty("input", {{"id", "slider"},
                       {"type", "range"},
                       {"min", "0"},
                       {"max", std::to_string(plan.waypoints_size() - 1)},
                       {"step", "1"},
                       {"value", "0"}});
  body.Leaf("span", {{"id", "counter"}}, "waypoint 0");
  body.Close();

  XmlWriter svg;
  Attrs root = SvgRootAttrs(kWidth, height);
  root.push_back({"class", "player picture"});
  svg.Open("svg", root);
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
  svg.Empty("rect", {{"width", Num(kWidth)}, {"height", Num(height)}, {"fill", "#f4f7fb"}});
  DrawSurface(svg, view, scene.ground, world.height() + world.width());
  for (int i = 0; i < plan.waypoints_size(); ++i) {
    Attrs frame = {{"class", "frame"},
                   {"data-waypoint", std::to_string(i)},
                   {"data-state", plan.waypoints(i).state()}};
    if (i > 0) frame.push_back({"display", "none"});
    svg.Open("g", frame);
    DrawStickFigure(svg, view, plan.waypoints(i), chains[i], style);
    svg.Close();
  }
  StickStyle replayed = style;
  replayed.colour = "#e07b00";
  replayed.line_px = 2.5;
  for (std::size_t i = 0; i < simulated.size(); ++i) {
    Attrs frame = {{"class", "simframe"}, {"data-waypoint", std::to_string(i)}};
    if (i > 0) frame.push_back({"display", "none"});
    svg.Open("g", frame);
    DrawStickFigure(svg, view, simulated[i], simulated_chains[i], replayed);
    svg.Close();
  }
  body.Raw(svg.Finish());
  body.Leaf("div", {{"id", "info"}, {"class", "info"}}, "");

  json data;
  data["joints"] = scene.joints;
  data["limits"] = json::object();
  for (const auto& [joint, limit] : plan.torque_limits()) data["limits"][joint] = limit;
  data["waypoints"] = json::array();
  for (const v1::RecoveryWaypoint& w : plan.waypoints())
    data["waypoints"].push_back(WaypointData(w, plan));
  const std::string script = "const PLAN = " + ScriptJson(data) + ";\n" + std::string(kScript);
  return HtmlPage(scene.title, body.Finish(), script);
}

}  // namespace foothold::render
