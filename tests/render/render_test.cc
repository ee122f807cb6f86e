// client/render: the SVG writer escapes what it is given, numbers and the y axis are right,
// surfaces parse from the registry's JSON, key frames keep every contact change, and every
// picture and page is well-formed XML (libxml2) with the frames it claims, even when robot and
// contact names are full of markup.
#include <cmath>
#include <string>

#include "client/render/html_page.h"
#include "client/render/kstep_figure.h"
#include "client/render/kstep_player.h"
#include "client/render/recovery_figure.h"
#include "client/render/recovery_map_figure.h"
#include "client/render/recovery_player.h"
#include "client/render/stick_figure.h"
#include "client/render/surface_shape.h"
#include "client/render/svg.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "xml_check.h"

namespace foothold::render {
namespace {

using ::foothold::testing::XmlError;
using ::foothold::testing::XPathValues;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// Names a careless writer would turn into broken markup.
const std::string kNastyJoint = "kn<e>e&\"1\"";
const std::string kNastyContact = "to'e]]></script>&amp;";

void SetPoint(v1::RecoveryWaypoint* w, const std::string& name, double x, double y) {
  v1::Vec2& p = (*w->mutable_points())[name];
  p.set_x(x);
  p.set_y(y);
}

// A two-link robot lying down and sitting up: states "heel+<nasty>" then "heel", `n`
// waypoints, the change at n/2.
v1::RecoveryPlan SittingUp(int n) {
  v1::RecoveryPlan plan;
  plan.set_feasible(true);
  plan.set_contact_changes(1);
  (*plan.mutable_torque_limits())[kNastyJoint] = 50;
  for (int i = 0; i < n; ++i) {
    const double a = M_PI / 2 * i / (n - 1);  // the upper link rises from lying to upright
    v1::RecoveryWaypoint* w = plan.add_waypoints();
    const bool lying = i < n / 2;
    w->set_state(lying ? "heel+" + kNastyContact : "heel");
    w->add_contacts("heel");
    if (lying) w->add_contacts(kNastyContact);
    SetPoint(w, "foot", 0, 0);
    SetPoint(w, "heel", 0, 0);
    SetPoint(w, kNastyJoint, 0.5, 0);
    SetPoint(w, "hand", 0.5 + 0.5 * std::cos(a), 0.5 * std::sin(a));
    SetPoint(w, kNastyContact, 0.5 + 0.5 * std::cos(a), 0.5 * std::sin(a));
    SetPoint(w, "toe", 0.0, 0.1);  // off the chain: hangs on the base
    (*w->mutable_tau())[kNastyJoint] = 40.0 * std::cos(a);
    w->set_torque_ratio(0.8 * std::cos(a));
    v1::Vec2& f = (*w->mutable_forces())["heel"];
    f.set_y(100);
  }
  return plan;
}

// A surface as footholdd sends it (v1::Surface.geometry).
void AddPoints(v1::Polyline* line, std::initializer_list<std::pair<double, double>> points) {
  for (auto [x, y] : points) {
    v1::Vec2* p = line->add_points();
    p->set_x(x);
    p->set_y(y);
  }
}

v1::SurfaceLoop* AddCircle(v1::Surface& s, double x, double y, double r) {
  v1::SurfaceLoop* loop = s.mutable_geometry()->add_loops();
  loop->mutable_circle()->mutable_center()->set_x(x);
  loop->mutable_circle()->mutable_center()->set_y(y);
  loop->mutable_circle()->set_radius(r);
  return loop;
}

// A 10 x 5 room with a round obstacle of radius 1.5 in its middle.
v1::Surface RoomSurface(const std::string& name) {
  v1::Surface s;
  s.set_name(name);
  v1::SurfaceLoop* room = s.mutable_geometry()->add_loops();
  AddPoints(room->mutable_polygon(), {{0, 0}, {10, 0}, {10, 5}, {0, 5}});
  room->set_free_inside(true);
  AddCircle(s, 5, 2.5, 1.5)->set_free_inside(false);
  return s;
}

RecoveryScene Flat() {
  v1::Surface flat;
  flat.set_name("fl<a>t");
  AddPoints(flat.mutable_geometry()->add_loops()->mutable_profile(), {{-10, 0}, {10, 0}});
  absl::StatusOr<SurfaceShape> ground = SurfaceShapeFromProto(flat);
  EXPECT_TRUE(ground.ok()) << ground.status();
  return {"sitting <up> & \"down\"", *ground, {kNastyJoint}};
}

TEST(SvgWriter, EscapesTextAndAttributes) {
  EXPECT_EQ(XmlEscape("a<b&c\"d'e>"), "a&lt;b&amp;c&quot;d&apos;e&gt;");
  EXPECT_EQ(XmlEscape(std::string("bell\x07tab\t")), "belltab\t");
  XmlWriter w;
  w.Open("svg", {{"xmlns", "http://www.w3.org/2000/svg"}, {"data-name", kNastyJoint}});
  w.Leaf("text", {}, kNastyContact);
  const std::string doc = w.Finish();
  ASSERT_EQ(XmlError(doc), "") << doc;
  EXPECT_THAT(XPathValues(doc, "/svg:svg/@data-name"), ElementsAre(kNastyJoint));
  EXPECT_THAT(XPathValues(doc, "//svg:text"), ElementsAre(kNastyContact));
  // The checker itself rejects what is not XML.
  EXPECT_NE(XmlError("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(XmlError("<svg>"), "");
}

TEST(SvgWriter, NumbersAndTheYAxis) {
  EXPECT_EQ(Num(1.0), "1");
  EXPECT_EQ(Num(2.346), "2.35");
  EXPECT_EQ(Num(-0.001), "0");
  EXPECT_EQ(Num(-3.5), "-3.5");
  EXPECT_EQ(Num(std::nan("")), "0");
  Box world;
  world.Add(Point{0, 0});
  world.Add(Point{10, 5});
  const Viewport view(world, 0, 0, 200, 200);  // wider than tall: 20 px per metre, centred
  EXPECT_DOUBLE_EQ(view.scale(), 20);
  EXPECT_DOUBLE_EQ(view.X(0), 0);
  EXPECT_DOUBLE_EQ(view.Y(5), 50);   // the top of the world is the top of the picture
  EXPECT_DOUBLE_EQ(view.Y(0), 150);  // y up: higher world y, smaller pixel y
}

TEST(SurfaceShape, ReadsTheWireGeometryAndNamesBadLoops) {
  absl::StatusOr<SurfaceShape> room = SurfaceShapeFromProto(RoomSurface("thesis-room"));
  ASSERT_TRUE(room.ok()) << room.status();
  ASSERT_EQ(room->loops.size(), 2u);
  EXPECT_EQ(room->loops[0].kind, SurfaceLoop::Kind::kPolygon);
  EXPECT_TRUE(room->loops[0].free_inside);
  EXPECT_EQ(room->loops[1].kind, SurfaceLoop::Kind::kCircle);
  EXPECT_FALSE(room->loops[1].free_inside);
  EXPECT_EQ(Bounds(*room).xmax, 10);
  v1::Surface bad;
  AddPoints(bad.mutable_geometry()->add_loops()->mutable_profile(), {{0, 0}, {1, 0}});
  AddCircle(bad, 0, 0, -1);
  absl::StatusOr<SurfaceShape> refused = SurfaceShapeFromProto(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.status().message(), HasSubstr("loops[1].circle.radius"));
  v1::Surface one_point;
  AddPoints(one_point.mutable_geometry()->add_loops()->mutable_polygon(), {{0, 0}, {1, 0}});
  EXPECT_THAT(SurfaceShapeFromProto(one_point).status().message(), HasSubstr("loops[0].polygon"));
  bad.mutable_geometry()->add_loops();  // no shape
  EXPECT_FALSE(SurfaceShapeFromProto(bad).ok());
  // A surface from a footholdd that sends only the JSON: refused, not drawn empty.
  v1::Surface old;
  old.set_name("old");
  old.set_json(R"({"name": "old", "loops": [{"profile": [[0,0],[1,0]]}]})");
  EXPECT_THAT(SurfaceShapeFromProto(old).status().message(), HasSubstr("without its geometry"));
}

TEST(KeyFrames, KeepEveryContactChangeAndFillTheGaps) {
  const v1::RecoveryPlan plan = SittingUp(101);
  const std::vector<int> frames = KeyFrames(plan, 8);
  EXPECT_EQ(frames.size(), 8u);
  EXPECT_EQ(frames.front(), 0);
  EXPECT_EQ(frames.back(), 100);
  EXPECT_THAT(frames, ::testing::Contains(50));  // the first waypoint of "heel"
  EXPECT_TRUE(std::is_sorted(frames.begin(), frames.end()));
  // Fewer frames than changes asked: the changes stay.
  EXPECT_THAT(KeyFrames(plan, 1), ElementsAre(0, 50, 100));
  // A short plan is drawn whole.
  EXPECT_EQ(KeyFrames(SittingUp(5), 12).size(), 5u);
}

TEST(RecoveryStrip, IsWellFormedAndDrawsTheFramesItNames) {
  const v1::RecoveryPlan plan = SittingUp(101);
  absl::StatusOr<std::string> svg = RecoveryStripSvg(Flat(), plan, 8);
  ASSERT_TRUE(svg.ok()) << svg.status();
  ASSERT_EQ(XmlError(*svg), "") << *svg;
  const std::vector<std::string> said = XPathValues(*svg, "/svg:svg/@data-waypoints");
  ASSERT_EQ(said.size(), 1u);
  std::vector<std::string> drawn = XPathValues(*svg, "//svg:g[@class='frame']/@data-waypoint");
  std::string joined;
  for (const std::string& d : drawn) joined += (joined.empty() ? "" : " ") + d;
  EXPECT_EQ(joined, said[0]);
  EXPECT_EQ(drawn.size(), 8u);
  EXPECT_THAT(XPathValues(*svg, "//svg:desc")[0], HasSubstr("8 of 101 waypoints drawn"));
  // Each frame labelled with its state (wrapped at '+') and its ratio with the peak joint.
  const std::vector<std::string> states = XPathValues(*svg, "//svg:g[@class='frame']/@data-state");
  EXPECT_EQ(states.front(), "heel+" + kNastyContact);
  EXPECT_EQ(states.back(), "heel");
  EXPECT_THAT(XPathValues(*svg, "//svg:text[@class='state']"), ::testing::Contains("heel"));
  EXPECT_THAT(XPathValues(*svg, "//svg:text[@class='ratio']")[0],
              HasSubstr("0.8 (" + kNastyJoint + ")"));
  // Contacts marked: two in the lying frames, one sitting.
  EXPECT_EQ(XPathValues(*svg, "//svg:g[@data-waypoint='0']//svg:circle[@class='contact']").size(),
            2u);
  EXPECT_EQ(XPathValues(*svg, "//svg:g[@data-waypoint='100']//svg:circle[@class='contact']").size(),
            1u);
}

TEST(RecoveryStrip, MissingChainPointIsAnErrorNamingIt) {
  v1::RecoveryPlan plan = SittingUp(5);
  plan.mutable_waypoints(3)->mutable_points()->erase("hand");
  absl::StatusOr<std::string> svg = RecoveryStripSvg(Flat(), plan);
  ASSERT_FALSE(svg.ok());
  EXPECT_THAT(svg.status().message(), HasSubstr("waypoint 3 has no point 'hand'"));
}

TEST(RecoveryPlayer, OneFramePerWaypointAndAScriptThatCannotBreakOut) {
  const v1::RecoveryPlan plan = SittingUp(37);
  absl::StatusOr<std::string> html = RecoveryPlayerHtml(Flat(), plan);
  ASSERT_TRUE(html.ok()) << html.status();
  ASSERT_EQ(XmlError(*html), "") << *html;
  const std::vector<std::string> frames =
      XPathValues(*html, "//svg:g[@class='frame']/@data-waypoint");
  ASSERT_EQ(frames.size(), 37u);
  for (int i = 0; i < 37; ++i) EXPECT_EQ(frames[i], std::to_string(i));
  // Only the first frame shows before the script runs.
  EXPECT_EQ(XPathValues(*html, "//svg:g[@class='frame'][not(@display)]").size(), 1u);
  EXPECT_EQ(XPathValues(*html, "//h:input[@id='slider']/@max"), std::vector<std::string>{"36"});
  EXPECT_EQ(XPathValues(*html, "//h:button[@id='play']").size(), 1u);
  const std::vector<std::string> scripts = XPathValues(*html, "//h:script");
  ASSERT_EQ(scripts.size(), 1u);
  EXPECT_THAT(scripts[0], HasSubstr("const PLAN = "));
  EXPECT_THAT(scripts[0], Not(HasSubstr("</script")));
  EXPECT_THAT(*html, Not(HasSubstr("http://cdn")));  // self-contained
  EXPECT_EQ(XPathValues(*html, "//svg:line[@class='force']").size(), 37u);
}

TEST(ScriptJson, EscapesMarkupCharacters) {
  EXPECT_EQ(ScriptJson(nlohmann::json{{"a", "</script>&"}}),
            R"({"a":"\u003c/script\u003e\u0026"})");
}

KStepScene Room() {
  absl::StatusOr<SurfaceShape> room = SurfaceShapeFromProto(RoomSurface("room"));
  EXPECT_TRUE(room.ok());
  return {"room & <obstacle>", *room, {8.5, 1}, 0.5};
}

TEST(KStepFigures, PlanAndMapAreWellFormedWithTheirParts) {
  v1::KStepPlan plan;
  plan.set_feasible(true);
  plan.set_contacts(2);
  for (auto [x, y] : {std::pair{1.0, 1.0}, {4.0, 5.0}, {10.0, 3.0}, {8.6, 1.2}}) {
    v1::Vec2* p = plan.add_points();
    p->set_x(x);
    p->set_y(y);
  }
  const std::string svg = KStepPlanSvg(Room(), plan, {1, 1});
  ASSERT_EQ(XmlError(svg), "") << svg;
  EXPECT_EQ(XPathValues(svg, "//svg:circle[@class='bounce']").size(), 2u);
  EXPECT_EQ(XPathValues(svg, "//svg:circle[@class='goal']").size(), 1u);
  const std::string html = KStepPlanHtml(Room(), plan, {1, 1});
  ASSERT_EQ(XmlError(html), "") << html;
  EXPECT_EQ(XPathValues(html, "//svg:circle[@id='robot']").size(), 1u);

  v1::KStepExport e;
  e.mutable_params()->set_ds(1);
  for (int i = 0; i < 3; ++i) {
    v1::KStepPoint* p = e.add_points();
    p->set_x(i);
  }
  auto traj = [&](int from, int to, std::optional<int> k) {
    v1::KStepTrajectory* t = e.add_trajectories();
    t->set_from(from);
    t->set_to(to);
    if (k) t->set_k(*k);
  };
  traj(0, 1, 3);
  traj(0, 2, 1);
  traj(1, 0, std::nullopt);
  traj(2, 0, 0);
  EXPECT_THAT(PointKNumbers(e),
              ElementsAre(std::optional<int>(1), std::nullopt, std::optional<int>(0)));
  const std::string map = KStepMapSvg(Room(), e);
  ASSERT_EQ(XmlError(map), "") << map;
  EXPECT_THAT(XPathValues(map, "//svg:circle[@class='point']/@data-k"),
              ElementsAre("1", "none", "0"));
  EXPECT_THAT(XPathValues(map, "//svg:text[@class='legend']"),
              ElementsAre(HasSubstr("cannot reach"), HasSubstr("k = 0"), HasSubstr("k = 1")));
  ASSERT_EQ(XmlError(KStepMapHtml(Room(), e)), "");
}

TEST(RecoveryMapFigure, OneBarGroupPerState) {
  v1::RecoveryExport e;
  e.set_robot(kNastyJoint);
  for (const char* s : {"heel+toe", "toe+hand"}) {
    v1::RecoveryStateSummary* st = e.add_states();
    st->set_state(s);
    st->set_vertices(10);
    st->set_edges(20);
  }
  const std::string svg = RecoveryMapSvg("map <x>", e);
  ASSERT_EQ(XmlError(svg), "") << svg;
  EXPECT_THAT(XPathValues(svg, "//svg:g[@class='state']/@data-state"),
              ElementsAre("heel+toe", "toe+hand"));
  const std::string html = RecoveryMapHtml("map <x>", e);
  ASSERT_EQ(XmlError(html), "") << html;
  EXPECT_EQ(XPathValues(html, "//h:td").size(), 6u);
  // No lattice sent: no ground strip.
  EXPECT_TRUE(XPathValues(svg, "//svg:g[@class='coverage']/@data-positions").empty());
}

TEST(RecoveryMapFigure, TheGroundStripTicksEveryLatticePositionAndBarsItsContacts) {
  v1::RecoveryExport e;
  e.set_lattice_step(0.1);
  e.set_coarsest_step(0.4);
  const double positions[] = {0.0, 0.4, 0.6, 0.7, 0.8, 1.2};
  const int contacts[] = {3, 0, 7, 9, 2, 1};
  for (int i = 0; i < 6; ++i) {
    e.add_lattice_positions(positions[i]);
    e.add_contacts_at(contacts[i]);
  }
  const std::string svg = RecoveryMapSvg("adaptive", e);
  ASSERT_EQ(XmlError(svg), "") << svg;
  EXPECT_THAT(XPathValues(svg, "//svg:g[@class='coverage']/@data-positions"), ElementsAre("6"));
  EXPECT_EQ(XPathValues(svg, "//svg:g[@class='coverage']/svg:line/@x1").size(), 6u);
  // A bar for each position holding contacts, the tallest for the most.
  const std::vector<std::string> heights =
      XPathValues(svg, "//svg:g[@class='coverage']/svg:rect/@height");
  ASSERT_EQ(heights.size(), 5u);
  EXPECT_EQ(heights[2], "60");
  EXPECT_THAT(XPathValues(svg, "//svg:g[@class='coverage']/svg:text"),
              ::testing::Contains(HasSubstr("adaptive lattice positions (spacing 0.1 to 0.4 m)")));
}

}  // namespace
}  // namespace foothold::render
