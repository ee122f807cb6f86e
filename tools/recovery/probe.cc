// Development probe (not a test): builds a map and reports its connectivity per contact state,
// which vertices the supine pose reaches and which reach standing, and the supine and prone
// queries at several uniform limits. `recovery_probe --help` lists the build parameters it
// overrides.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <set>

#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/named_poses.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/standing.h"
#include "tools/recovery/tool_inputs.h"

using namespace foothold;
using namespace foothold::pim;

namespace {

struct Flags {
  tools::ToolInputs inputs;
  RecoveryBuildParams params;
  double tilt_deg = -1.0;  // < 0: the standing goal's own upright tolerance
  bool no_standing = false;
  bool make_contacts = false;
  std::string from_state;  // flood from every vertex of this state instead of supine's
  std::string cache;       // load the map from here if it is there, else build it and save it
  std::string list_state;  // with from_state: list every vertex of this state
};

// Everything the reports share.
struct Probe {
  robot::RobotModel model;
  geometry::Surface flat;
  Roadmap map;
  StandingGoal standing;
  std::vector<std::string> names;
  std::map<ContactState, std::vector<int>> members;  // vertices per contact state
};

Probe BuildProbe(Flags& flags) {
  Probe p{tools::OrExit(tools::LoadRobot(flags.inputs), "robot"),
          tools::OrExit(tools::LoadGround(flags.inputs), "ground"),
          {},
          {},
          {},
          {}};
  p.standing = tools::OrExit(StandingFor(p.model), "standing goal");
  if (flags.tilt_deg >= 0) p.standing.upright_tolerance = flags.tilt_deg * std::numbers::pi / 180;
  RecoveryBuildParams& params = flags.params;
  params.threads = 2;
  if (!flags.no_standing) {
    params.extra_poses = StandingPoses(p.model, p.flat, p.standing, params.sampling.step);
    std::cout << params.extra_poses.size() << " upright standing poses added\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<Roadmap> map = absl::NotFoundError("no cache");
  if (!flags.cache.empty()) {
    std::ifstream in(flags.cache, std::ios::binary);
    if (in) map = Roadmap::Deserialize(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  if (!map.ok()) {
    map = BuildRoadmap(p.model, p.flat, params);
    if (map.ok() && !flags.cache.empty()) {
      std::ofstream(flags.cache, std::ios::binary) << map->Serialize();
    }
  }
  p.map = tools::OrExit(std::move(map), "map");
  std::cout << "map: " << p.map.vertices().size() << " vertices, " << p.map.edges().size()
            << " edges, built or loaded in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s, " << p.map.memory_bytes() / 1e6 << " MB\n";
  p.names = p.model.contact_names();
  for (int v = 0; v < static_cast<int>(p.map.vertices().size()); ++v)
    p.members[p.map.vertices()[v].state].push_back(v);
  return p;
}

// Supine: heel, knee, hip, shoulder, elbow, hand on the ground wherever the ground is.
Eigen::VectorXd Supine(const Probe& p) {
  Eigen::VectorXd supine(7);
  supine << 0.0, 0.0, std::numbers::pi / 2, 0.0, 0.0, std::numbers::pi, 0.0;
  const double s0 = 0.5 * p.flat.total_length();
  std::vector<ik::SurfaceTarget> targets = {{0, s0},       {2, s0 - 0.25}, {3, s0 - 0.5},
                                            {4, s0 - 1.0}, {5, s0 - 1.25}, {6, s0 - 1.5}};
  const ik::IkResult r = ik::SolveIkOnSurface(
      p.model, p.flat, targets, ik::AnchorSeed(p.model, supine, 0, p.flat.PointAt(s0).position));
  return r.converged ? r.q : supine;
}

// Prone: face down, toes tucked (toe and knee on the ground), arm stretched beyond the head.
Eigen::VectorXd Prone(const Probe& p, const PoseChecker& poses) {
  const double s0 = 0.5 * p.flat.total_length(), knee_toe = std::hypot(0.12, 0.25);
  std::vector<ik::SurfaceTarget> targets = {{1, s0},
                                            {2, s0 + knee_toe},
                                            {3, s0 + knee_toe + 0.25},
                                            {4, s0 + knee_toe + 0.75},
                                            {5, s0 + knee_toe + 1.0},
                                            {6, s0 + knee_toe + 1.25}};
  Eigen::VectorXd seed(7);
  seed << 0.0, 0.12, -std::numbers::pi / 2 + 0.4, 0.0, 0.0, std::numbers::pi, 0.0;
  seed = ik::AnchorSeed(p.model, seed, 1, p.flat.PointAt(s0).position);
  const ik::IkResult r = ik::SolveIkOnSurface(p.model, p.flat, targets, seed);
  std::string why;
  std::cout << "prone IK " << (r.converged ? "ok" : r.reason) << ", touches "
            << StateName(poses.Touching(r.q), p.names) << ", feasible "
            << poses.Feasible(r.q, poses.Touching(r.q), {}, nullptr, &why) << " " << why << "\n";
  return r.q;
}

// Per contact state: its vertices, the edges inside it and how many components they form.
void ReportStates(const Probe& p) {
  for (auto& [st, vs] : p.members) {
    std::map<int, int> parent;
    for (int v : vs) parent[v] = v;
    std::function<int(int)> find = [&](int x) {
      return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    int intra = 0;
    for (int v : vs) {
      auto [lo, hi] = p.map.OutEdges(v);
      for (int i = lo; i < hi; ++i) {
        const Edge& e = p.map.edges()[i];
        if (p.map.vertices()[e.to].state != st) continue;
        ++intra;
        parent[find(e.from)] = find(e.to);
      }
    }
    std::set<int> roots;
    for (int v : vs) roots.insert(find(v));
    std::cout << "state " << StateName(st, p.names) << ": " << vs.size() << " vertices, " << intra
              << " intra edges, " << roots.size() << " components\n";
  }
}

void ReportFeet(const Probe& p, const RecoveryPlanner& planner) {
  for (int v : p.map.VerticesIn(p.standing.feet)) {
    const kinematics::Kinematics k(p.model, p.map.vertices()[v].q);
    std::cout << "feet vertex " << v << ": torso tilt "
              << std::remainder(k.link_frame(p.standing.upright_link).angle, 2 * std::numbers::pi) *
                     180 / std::numbers::pi
              << " deg, hip height "
              << p.flat.SignedDistance(k.ContactPosition(p.standing.height_point)) << " m"
              << (planner.IsStanding(v, p.standing) ? " (standing)" : "") << "\n";
  }
}

// Vertices reachable from `open` along the map's edges (forward) or against them.
std::vector<char> Flood(const Roadmap& map, std::vector<int> open, bool forward) {
  const int n = static_cast<int>(map.vertices().size());
  std::vector<std::vector<int>> into(n);
  if (!forward) {
    for (const Edge& e : map.edges()) into[e.to].push_back(e.from);
  }
  std::vector<char> seen(n, 0);
  for (int v : open) seen[v] = 1;
  while (!open.empty()) {
    const int v = open.back();
    open.pop_back();
    std::vector<int> next;
    if (forward) {
      auto [lo, hi] = map.OutEdges(v);
      for (int i = lo; i < hi; ++i) next.push_back(map.edges()[i].to);
    } else {
      next = into[v];
    }
    for (int u : next) {
      if (!seen[u]) {
        seen[u] = 1;
        open.push_back(u);
      }
    }
  }
  return seen;
}

// Of `vertices`: how many the start reaches, how many reach the goal, and how many both.
struct ReachCount {
  int from = 0, to = 0, both = 0;
};

ReachCount CountReach(const std::vector<int>& vertices, const std::vector<char>& from_start,
                      const std::vector<char>& to_goal) {
  ReachCount n;
  for (int v : vertices) {
    n.from += from_start[v];
    n.to += to_goal[v];
    n.both += from_start[v] && to_goal[v];
  }
  return n;
}

// Does a vertex of `more` that reaches the goal share pose `q`'s placement and join it?
bool JoinsGoalSide(const Probe& p, const MotionChecker& motions, const Placement& placement,
                   ContactState more, const std::vector<double>& at, const Eigen::VectorXd& q,
                   const std::vector<char>& to_goal) {
  for (int u : p.map.VerticesIn(more)) {
    if (!to_goal[u]) continue;
    const kinematics::Kinematics ku(p.model, p.map.vertices()[u].q);
    bool same = true;
    std::size_t i = 0;
    for (int a : ActiveContacts(more))
      same = same && std::abs(p.flat.ClosestPoint(ku.ContactPosition(a)).s - at[i++]) < 1e-6;
    if (!same) continue;
    Motion mu;
    if (motions.Reachable(placement, placement, q, p.map.vertices()[u].q, {}, &mu)) return true;
  }
  return false;
}

// Contact-making moves grown from every vertex the start reaches: bring one more point down
// where it is nearest the ground, contacts held; does that reach the goal side?
void ReportContactMaking(const Probe& p, const PoseChecker& poses,
                         const std::vector<char>& from_start, const std::vector<char>& to_goal) {
  const ContactGeometry geometry(p.model);
  const MotionChecker motions(poses, ReachParams{});
  std::map<ContactState, int> made, joined;
  for (int v = 0; v < static_cast<int>(p.map.vertices().size()); ++v) {
    if (!from_start[v]) continue;
    const Vertex& x = p.map.vertices()[v];
    const kinematics::Kinematics k(p.model, x.q);
    std::vector<double> sl;
    for (int c : ActiveContacts(x.state)) sl.push_back(p.flat.ClosestPoint(k.ContactPosition(c)).s);
    const Placement here = PlacementAt(x.state, sl, geometry);
    for (int c = 0; c < p.model.num_contacts(); ++c) {
      if (Has(x.state, c)) continue;
      const Eigen::Vector2d pc = k.ContactPosition(c);
      if (p.flat.SignedDistance(pc) > 0.3) continue;
      std::vector<ik::PointTarget> targets = ik::TargetsOnSurface(p.flat, here.Targets());
      targets.push_back({c, p.flat.ClosestPoint(pc).position});
      const ik::IkResult r = ik::SolveIk(p.model, targets, x.q);
      const ContactState more = With(x.state, c);
      if (!r.converged || !poses.Feasible(r.q, x.state) || !poses.Feasible(r.q, more)) continue;
      Motion m;
      if (!motions.Reachable(here, here, x.q, r.q, {}, &m)) continue;
      ++made[more];
      std::vector<double> sm;
      const kinematics::Kinematics km(p.model, r.q);
      for (int a : ActiveContacts(more)) sm.push_back(p.flat.ClosestPoint(km.ContactPosition(a)).s);
      const Placement pm = PlacementAt(more, sm, geometry);
      if (JoinsGoalSide(p, motions, pm, more, sm, r.q, to_goal)) ++joined[more];
    }
  }
  for (const auto& [st, count] : made) {
    std::cout << "made " << StateName(st, p.names) << ": " << count
              << " poses, joined to the goal side " << joined[st] << "\n";
  }
}

// Which vertices the supine pose reaches (F) and which reach a standing vertex (R), ignoring
// masks: where the two sets meet nowhere, the map has no path whatever the limits.
void ReportReach(const Flags& flags, const Probe& p, const PoseChecker& poses,
                 const RecoveryPlanner& planner, const Eigen::VectorXd& supine) {
  int start = -1;
  double nearest = 1e9;
  const double offset =
      0.5 * p.flat.total_length() - p.flat.ClosestPoint(Eigen::Vector2d(supine[0], supine[1])).s;
  const Eigen::VectorXd canonical = TranslateAlong(p.flat, supine, offset);
  for (int v : p.map.VerticesIn(poses.Touching(supine))) {
    const double d = poses.Travel(p.map.vertices()[v].q, canonical);
    if (d < nearest) {
      nearest = d;
      start = v;
    }
  }
  std::vector<int> goals;
  for (int v : p.map.VerticesIn(p.standing.feet)) {
    if (planner.IsStanding(v, p.standing)) goals.push_back(v);
  }
  std::cout << "supine's nearest vertex " << start << " (" << nearest << " m away), "
            << goals.size() << " standing vertices\n";
  if (start < 0) return;
  const std::vector<char> from_start = Flood(p.map, {start}, true);
  const std::vector<char> to_goal = Flood(p.map, goals, false);
  if (flags.make_contacts) ReportContactMaking(p, poses, from_start, to_goal);
  for (const auto& [st, vs] : p.members) {
    const ReachCount n = CountReach(vs, from_start, to_goal);
    std::cout << "reach " << StateName(st, p.names) << ": from supine " << n.from
              << ", to standing " << n.to << ", both " << n.both << " of " << vs.size() << "\n";
  }
}

// Which vertices any vertex of `from` reaches and which reach standing, per state: where a
// way up breaks, along the states a plan on another map goes through.
void ReportReachFromState(const Probe& p, const RecoveryPlanner& planner, ContactState from,
                          ContactState list_state) {
  std::vector<int> goals;
  for (int v : p.map.VerticesIn(p.standing.feet)) {
    if (planner.IsStanding(v, p.standing)) goals.push_back(v);
  }
  const std::vector<char> from_start = Flood(p.map, p.map.VerticesIn(from), true);
  const std::vector<char> to_goal = Flood(p.map, goals, false);
  for (const auto& [st, vs] : p.members) {
    const ReachCount n = CountReach(vs, from_start, to_goal);
    const std::vector<Sample> samples =
        SampleState(st, ContactGeometry(p.model), p.flat,
                    SamplingParams{p.map.info().lattice_step, p.map.info().coarsest_step});
    std::cout << "reach " << StateName(st, p.names) << " (" << samples.size() << " samples, step "
              << (samples.empty() ? 0.0 : samples[0].step) << "): from " << StateName(from, p.names)
              << " " << n.from << ", to standing " << n.to << ", both " << n.both << " of "
              << vs.size() << "\n";
    // Where along the ground (the base's x, 0.5 m bins): from / to / both.
    std::map<int, std::vector<int>> bins;
    for (int v : vs)
      bins[static_cast<int>(std::floor(p.map.vertices()[v].q[0] / 0.5))].push_back(v);
    if (st == list_state) {
      // Every vertex of this state: where its contacts are, how upright, how high the standing
      // goal's height point, and which floods reach it.
      const PoseChecker poses(p.model, p.flat, p.map.info().build_limits,
                              p.map.info().stability_margin);
      for (int v : vs) {
        const kinematics::Kinematics k(p.model, p.map.vertices()[v].q);
        std::cout << "   vertex " << v << " (lattice " << p.map.vertices()[v].lattice << ") at s";
        for (double x : ArcLengths(poses, p.map.vertices()[v].q, st)) std::cout << " " << x;
        std::cout << ", tilt "
                  << std::remainder(k.link_frame(p.standing.upright_link).angle,
                                    2 * std::numbers::pi) *
                         180 / std::numbers::pi
                  << " deg, height "
                  << p.flat.SignedDistance(k.ContactPosition(p.standing.height_point))
                  << " m; from " << int(from_start[v]) << ", to standing " << int(to_goal[v])
                  << (planner.IsStanding(v, p.standing) ? ", standing" : "") << "\n";
      }
    }
    std::cout << "   by x:";
    for (const auto& [bin, in_bin] : bins) {
      const ReachCount b = CountReach(in_bin, from_start, to_goal);
      std::cout << " [" << bin * 0.5 << "] " << b.from << "/" << b.to << "/" << b.both;
    }
    std::cout << "\n";
  }
}

// Supine and prone at uniform limits; a negative limit: that limit with the elbow at a quarter.
void ReportQueries(const Probe& p, const RecoveryPlanner& planner, const Eigen::VectorXd& supine,
                   const Eigen::VectorXd& prone) {
  for (const auto& [label, start] : {std::pair{"supine", supine}, std::pair{"prone", prone}})
    for (double limit : {100.0, 50.0, 40.0, 30.0, -50.0}) {
      std::cout << label << " ";
      QueryParams q;
      q.limits = Eigen::VectorXd::Constant(4, std::abs(limit));
      if (limit < 0) {
        q.limits[3] = std::abs(limit) / 4;
        std::cout << "(elbow " << q.limits[3] << ") ";
      }
      const auto t1 = std::chrono::steady_clock::now();
      absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, p.standing, q);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      if (!plan.ok()) {
        std::cout << limit << " Nm: error " << plan.status() << "\n";
        continue;
      }
      std::cout << limit << " Nm: " << (plan->feasible ? "feasible" : "infeasible: " + plan->reason)
                << " in " << ms << " ms, " << plan->waypoints.size() << " waypoints\n";
      for (ContactState s : plan->states) std::cout << "   " << StateName(s, p.names) << "\n";
      if (!plan->feasible) continue;
      std::cout << "   peak torque ratio per joint:";
      for (int j = 0; j < plan->peak_ratio.size(); ++j)
        std::cout << " " << p.model.joints()[j].name << " " << plan->peak_ratio[j];
      std::cout << "; length " << plan->length << " m, " << plan->exact_checks << " exact checks\n";
    }
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  flags.params.sampling.step = 0.2;
  CLI::App app("Connectivity and supine/prone reachability of one recovery map.", "recovery_probe");
  tools::AddInputFlags(app, flags.inputs);
  app.add_option("--step", flags.params.sampling.step, "lattice step (m)")->capture_default_str();
  app.add_option("--per-sample", flags.params.select.per_sample, "postures kept per sample")
      ->capture_default_str();
  app.add_option("--transition-links", flags.params.transition_links,
                 "edges tried from each vertex into each neighbouring state")
      ->capture_default_str();
  app.add_option("--contraction", flags.params.reach.contraction, "Reachable's contraction")
      ->capture_default_str();
  app.add_option("--random-candidates", flags.params.select.random_candidates,
                 "random seeds of Alg. 1 per sample")
      ->capture_default_str();
  app.add_option("--tilt-deg", flags.tilt_deg, "standing goal's upright tolerance (degrees)");
  app.add_flag("--no-standing", flags.no_standing, "do not add upright standing poses to the map");
  app.add_flag("--make-contacts", flags.make_contacts,
               "grow contact-making moves from every vertex supine reaches");
  app.add_option("--from-state", flags.from_state,
                 "flood from every vertex of this contact state (e.g. toe+knee+hip, or prone: the "
                 "state a named pose lies in) instead");
  app.add_option("--list-state", flags.list_state,
                 "with --from-state: every vertex of this contact state, where and how upright");
  app.add_option("--margin", flags.params.stability_margin, "the map's stability margin (m)")
      ->capture_default_str();
  app.add_option("--cache", flags.cache, "load the map from FILE if there, else build and save it");
  CLI11_PARSE(app, argc, argv);

  const Probe p = BuildProbe(flags);
  const PoseChecker poses(p.model, p.flat, p.model.torque_limits());
  const RecoveryPlanner planner(p.map, p.model, p.flat);
  const Eigen::VectorXd supine = Supine(p);
  ReportStates(p);
  ReportFeet(p, planner);
  if (!flags.from_state.empty()) {
    std::optional<ContactState> from = StateFromName(flags.from_state, p.names);
    if (!from) {  // a named pose: the state it lies in
      absl::StatusOr<Eigen::VectorXd> pose = NamedPose(p.model, p.flat, flags.from_state);
      if (pose.ok()) from = poses.Touching(*pose);
    }
    if (!from) {
      std::cerr << "--from-state: no contact state '" << flags.from_state << "'\n";
      return 2;
    }
    ContactState list_state = 0;
    if (!flags.list_state.empty()) {
      const std::optional<ContactState> listed = StateFromName(flags.list_state, p.names);
      if (!listed) {
        std::cerr << "--list-state: no contact state '" << flags.list_state << "'\n";
        return 2;
      }
      list_state = *listed;
    }
    ReportReachFromState(p, planner, *from, list_state);
    return 0;
  }
  ReportReach(flags, p, poses, planner, supine);
  ReportQueries(p, planner, supine, Prone(p, poses));
  return 0;
}
