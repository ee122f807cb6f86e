#include "kstep_player.h"

#include <algorithm>
#include <cmath>

#include "html_page.h"

namespace foothold::render {
namespace {

using nlohmann::json;

constexpr int kSteps = 400;

constexpr std::string_view kPlanScript = R"(
const robot = document.getElementById('robot');
const slider = document.getElementById('slider');
const info = document.getElementById('info');
const legs = [];
let total = 0;
for (let i = 0; i + 1 < PATH.px.length; ++i) {
  const a = PATH.px[i], b = PATH.px[i + 1];
  const wa = PATH.world[i], wb = PATH.world[i + 1];
  const metres = Math.hypot(wb[0] - wa[0], wb[1] - wa[1]);
  legs.push({a, b, metres, start: total});
  total += metres;
}
function show(step) {
  slider.value = String(step);
  const d = total * step / STEPS;
  let leg = 0;
  while (leg + 1 < legs.length && legs[leg].start + legs[leg].metres < d) ++leg;
  const l = legs[leg];
  const t = l.metres > 0 ? Math.min(1, (d - l.start) / l.metres) : 1;
  robot.setAttribute('cx', String(l.a[0] + (l.b[0] - l.a[0]) * t));
  robot.setAttribute('cy', String(l.a[1] + (l.b[1] - l.a[1]) * t));
  const contacts = Math.min(leg, PATH.contacts);
  info.textContent = 'flown ' + d.toFixed(2) + ' m of ' + total.toFixed(2) + ' m, ' + contacts +
      ' of ' + PATH.contacts + ' contacts made' + (step === STEPS ? ', in the goal' : '');
}
if (legs.length > 0) {
  playerControls(STEPS, 20);
  show(0);
}
)";

constexpr std::string_view kMapScript = R"(
const slider = document.getElementById('slider');
const info = document.getElementById('info');
const points = document.querySelectorAll('svg.kstep-map circle.point');
function show(limit) {
  let shown = 0;
  for (const p of points) {
    const k = p.getAttribute('data-k');
    const on = k !== 'none' && Number(k) <= limit;
    p.setAttribute('opacity', on ? '1' : '0.12');
    if (on) ++shown;
  }
  info.textContent = 'points with k \u2264 ' + limit + ': ' + shown + ' of ' + points.length +
      ' (the map is built backwards from the goal, one contact per layer)';
}
slider.addEventListener('input', () => show(Number(slider.value)));
show(Number(slider.value));
)";

void Controls(XmlWriter& body, const std::string& label, int max, int value, bool with_play) {
  body.Open("div", {{"class", "controls"}});
  if (with_play) body.Leaf("button", {{"id", "play"}, {"type", "button"}}, "play");
  body.Leaf("label", {{"for", "slider"}}, label);
  body.Empty("input", {{"id", "slider"},
                       {"type", "range"},
                       {"min", "0"},
                       {"max", std::to_string(max)},
                       {"step", "1"},
                       {"value", std::to_string(value)}});
  body.Close();
}

}  // namespace

std::string KStepPlanHtml(const KStepScene& scene, const v1::KStepPlan& plan, Point direction) {
  XmlWriter body;
  body.Leaf("h1", {}, scene.title);
  const bool animate = plan.feasible() && plan.points_size() >= 2;
  if (animate) Controls(body, "position along the plan", kSteps, 0, true);
  body.Raw(KStepPlanSvgElement(scene, plan, direction, animate));
  body.Leaf("div", {{"id", "info"}, {"class", "info"}},
            animate ? "" : "infeasible: " + plan.reason());
  if (!animate) return HtmlPage(scene.title, body.Finish(), "");
  const Viewport view = KStepViewport(scene, kKStepWidth, 0, kKStepHeader);
  json px = json::array(), world = json::array();
  for (const v1::Vec2& p : plan.points()) {
    px.push_back({view.X(p.x()), view.Y(p.y())});
    world.push_back({p.x(), p.y()});
  }
  const json path = {{"px", px}, {"world", world}, {"contacts", plan.contacts()}};
  const std::string script = "const STEPS = " + std::to_string(kSteps) +
                             ";\nconst PATH = " + ScriptJson(path) + ";\n" +
                             std::string(kPlayerControlsScript) + std::string(kPlanScript);
  return HtmlPage(scene.title, body.Finish(), script);
}

std::string KStepMapHtml(const KStepScene& scene, const v1::KStepExport& e) {
  int k_max = 0;
  for (const std::optional<int>& k : PointKNumbers(e)) {
    if (k) k_max = std::max(k_max, *k);
  }
  XmlWriter body;
  body.Leaf("h1", {}, scene.title);
  Controls(body, "show points with k up to", k_max, k_max, false);
  body.Leaf("div", {{"id", "info"}, {"class", "info"}}, "");
  body.Raw(KStepMapSvgElement(scene, e));
  return HtmlPage(scene.title, body.Finish(), kMapScript);
}

}  // namespace foothold::render
