// Development probe (not a test): builds a flat-ground map and reports its connectivity and the
// supine-to-standing queries at several uniform limits. PIM_STEP, PIM_K, PIM_LINKS, PIM_RAND
// override the build parameters.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <set>

#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/placement.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/query.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/standing.h"
#include "tests/pim/test_data.h"

using namespace foothold;
using namespace foothold::pim;

int main() {
  const robot::RobotModel model = LoadRobotForTools();
  const geometry::Surface flat =
      LoadGround(std::getenv("PIM_SURFACE") ? std::getenv("PIM_SURFACE") : "flat");
  RecoveryBuildParams params;
  params.sampling.step = std::getenv("PIM_STEP") ? std::atof(std::getenv("PIM_STEP")) : 0.2;
  params.threads = 2;
  if (std::getenv("PIM_K")) params.select.per_sample = std::atoi(std::getenv("PIM_K"));
  if (std::getenv("PIM_LINKS")) params.transition_links = std::atoi(std::getenv("PIM_LINKS"));
  if (std::getenv("PIM_C")) params.reach.contraction = std::atof(std::getenv("PIM_C"));
  if (std::getenv("PIM_RAND")) params.select.random_candidates = std::atoi(std::getenv("PIM_RAND"));
  StandingGoal standing = *StandingFor(model);
  if (std::getenv("PIM_TILT_DEG"))
    standing.upright_tolerance = std::atof(std::getenv("PIM_TILT_DEG")) * std::numbers::pi / 180;
  if (!std::getenv("PIM_NO_STANDING")) {
    params.extra_poses = StandingPoses(model, flat, standing, params.sampling.step);
    std::cout << params.extra_poses.size() << " upright standing poses added\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<Roadmap> map = BuildRoadmap(model, flat, params);
  if (!map.ok()) {
    std::cerr << map.status() << "\n";
    return 1;
  }
  std::cout << "built " << map->vertices().size() << " vertices, " << map->edges().size()
            << " edges in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s, " << map->memory_bytes() / 1e6 << " MB\n";
  std::vector<std::string> names;
  for (const auto& c : model.contacts()) names.push_back(c.name);
  Eigen::VectorXd supine(7);
  supine << 0.0, 0.0, std::numbers::pi / 2, 0.0, 0.0, std::numbers::pi, 0.0;
  {
    // Lay it on the ground wherever the ground is: heel, knee, hip, shoulder, elbow, hand.
    const double s0 = 0.5 * flat.total_length();
    std::vector<ik::SurfaceTarget> targets = {{0, s0},       {2, s0 - 0.25}, {3, s0 - 0.5},
                                              {4, s0 - 1.0}, {5, s0 - 1.25}, {6, s0 - 1.5}};
    const ik::IkResult r = ik::SolveIkOnSurface(
        model, flat, targets, ik::AnchorSeed(model, supine, 0, flat.PointAt(s0).position));
    if (r.converged) supine = r.q;
  }
  const PoseChecker poses(model, flat, model.torque_limits());
  const RecoveryPlanner planner(*map, model, flat);

  std::map<ContactState, std::vector<int>> members;
  for (int v = 0; v < static_cast<int>(map->vertices().size()); ++v)
    members[map->vertices()[v].state].push_back(v);
  for (auto& [st, vs] : members) {
    std::map<int, int> parent;
    for (int v : vs) parent[v] = v;
    std::function<int(int)> find = [&](int x) {
      return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    int intra = 0;
    for (int v : vs) {
      auto [lo, hi] = map->OutEdges(v);
      for (int i = lo; i < hi; ++i) {
        const Edge& e = map->edges()[i];
        if (map->vertices()[e.to].state != st) continue;
        ++intra;
        parent[find(e.from)] = find(e.to);
      }
    }
    std::set<int> roots;
    for (int v : vs) roots.insert(find(v));
    std::cout << "state " << StateName(st, names) << ": " << vs.size() << " vertices, " << intra
              << " intra edges, " << roots.size() << " components\n";
  }
  for (int v : map->VerticesIn(standing.feet)) {
    const kinematics::Kinematics k(model, map->vertices()[v].q);
    std::cout << "feet vertex " << v << ": torso tilt "
              << std::remainder(k.link_frame(standing.upright_link).angle, 2 * std::numbers::pi) *
                     180 / std::numbers::pi
              << " deg, hip height "
              << flat.SignedDistance(k.ContactPosition(standing.height_point)) << " m"
              << (planner.IsStanding(v, standing) ? " (standing)" : "") << "\n";
  }
  // Which vertices the supine pose reaches (F) and which reach a standing vertex (R), ignoring
  // masks: where the two sets meet nowhere, the map has no path whatever the limits.
  {
    const int n = static_cast<int>(map->vertices().size());
    int start = -1;
    double nearest = 1e9;
    const double offset =
        0.5 * flat.total_length() - flat.ClosestPoint(Eigen::Vector2d(supine[0], supine[1])).s;
    const Eigen::VectorXd canonical = TranslateAlong(flat, supine, offset);
    for (int v : map->VerticesIn(poses.Touching(supine))) {
      const double d = poses.Travel(map->vertices()[v].q, canonical);
      if (d < nearest) {
        nearest = d;
        start = v;
      }
    }
    std::vector<std::vector<int>> into(n);
    for (const Edge& e : map->edges()) into[e.to].push_back(e.from);
    auto flood = [&](std::vector<int> open, bool forward) {
      std::vector<char> seen(n, 0);
      for (int v : open) seen[v] = 1;
      while (!open.empty()) {
        const int v = open.back();
        open.pop_back();
        std::vector<int> next;
        if (forward) {
          auto [lo, hi] = map->OutEdges(v);
          for (int i = lo; i < hi; ++i) next.push_back(map->edges()[i].to);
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
    };
    std::vector<int> goals;
    for (int v : map->VerticesIn(standing.feet)) {
      if (planner.IsStanding(v, standing)) goals.push_back(v);
    }
    std::cout << "supine's nearest vertex " << start << " (" << nearest << " m away), "
              << goals.size() << " standing vertices\n";
    if (start >= 0) {
      const std::vector<char> from_start = flood({start}, true), to_goal = flood(goals, false);
      if (std::getenv("PIM_MAKE")) {
        // Contact-making moves grown from every vertex the start reaches: bring one more point
        // down where it is nearest the ground, contacts held; does that reach the goal side?
        const ContactGeometry geometry(model);
        const MotionChecker motions(poses, ReachParams{});
        std::map<ContactState, int> made, joined;
        for (int v = 0; v < n; ++v) {
          if (!from_start[v]) continue;
          const Vertex& x = map->vertices()[v];
          const kinematics::Kinematics k(model, x.q);
          std::vector<double> sl;
          for (int c : ActiveContacts(x.state))
            sl.push_back(flat.ClosestPoint(k.ContactPosition(c)).s);
          const Placement here = PlacementAt(x.state, sl, geometry);
          for (int c = 0; c < model.num_contacts(); ++c) {
            if (Has(x.state, c)) continue;
            const Eigen::Vector2d pc = k.ContactPosition(c);
            if (flat.SignedDistance(pc) > 0.3) continue;
            std::vector<ik::PointTarget> targets = ik::TargetsOnSurface(flat, here.Targets());
            targets.push_back({c, flat.ClosestPoint(pc).position});
            const ik::IkResult r = ik::SolveIk(model, targets, x.q);
            const ContactState more = With(x.state, c);
            if (!r.converged || !poses.Feasible(r.q, x.state) || !poses.Feasible(r.q, more))
              continue;
            Motion m;
            if (!motions.Reachable(here, here, x.q, r.q, {}, &m)) continue;
            ++made[more];
            // Posture edges to goal-side vertices of the larger state at the same placement.
            std::vector<double> sm;
            const kinematics::Kinematics km(model, r.q);
            for (int a : ActiveContacts(more))
              sm.push_back(flat.ClosestPoint(km.ContactPosition(a)).s);
            const Placement pm = PlacementAt(more, sm, geometry);
            for (int u : map->VerticesIn(more)) {
              if (!to_goal[u]) continue;
              const kinematics::Kinematics ku(model, map->vertices()[u].q);
              bool same = true;
              std::size_t i = 0;
              for (int a : ActiveContacts(more))
                same =
                    same && std::abs(flat.ClosestPoint(ku.ContactPosition(a)).s - sm[i++]) < 1e-6;
              if (!same) continue;
              Motion mu;
              if (motions.Reachable(pm, pm, r.q, map->vertices()[u].q, {}, &mu)) {
                ++joined[more];
                break;
              }
            }
          }
        }
        for (const auto& [st, count] : made) {
          std::cout << "made " << StateName(st, names) << ": " << count
                    << " poses, joined to the goal side " << joined[st] << "\n";
        }
      }
      for (const auto& [st, vs] : members) {
        int f = 0, r = 0, both = 0;
        for (int v : vs) {
          f += from_start[v];
          r += to_goal[v];
          both += from_start[v] && to_goal[v];
        }
        std::cout << "reach " << StateName(st, names) << ": from supine " << f << ", to standing "
                  << r << ", both " << both << " of " << vs.size() << "\n";
      }
    }
  }
  // Prone: face down, toes tucked (toe and knee on the ground), arm stretched beyond the head.
  Eigen::VectorXd prone = supine;
  {
    const double s0 = 0.5 * flat.total_length(), knee_toe = std::hypot(0.12, 0.25);
    std::vector<ik::SurfaceTarget> targets = {{1, s0},
                                              {2, s0 + knee_toe},
                                              {3, s0 + knee_toe + 0.25},
                                              {4, s0 + knee_toe + 0.75},
                                              {5, s0 + knee_toe + 1.0},
                                              {6, s0 + knee_toe + 1.25}};
    Eigen::VectorXd seed(7);
    seed << 0.0, 0.12, -std::numbers::pi / 2 + 0.4, 0.0, 0.0, std::numbers::pi, 0.0;
    seed = ik::AnchorSeed(model, seed, 1, flat.PointAt(s0).position);
    const ik::IkResult r = ik::SolveIkOnSurface(model, flat, targets, seed);
    std::string why;
    std::cout << "prone IK " << (r.converged ? "ok" : r.reason) << ", touches "
              << StateName(poses.Touching(r.q), names) << ", feasible "
              << poses.Feasible(r.q, poses.Touching(r.q), {}, nullptr, &why) << " " << why << "\n";
    prone = r.q;
  }
  for (const auto& [label, start] : {std::pair{"supine", supine}, std::pair{"prone", prone}})
    for (double limit : {100.0, 50.0, 40.0, 30.0, -50.0}) {
      std::cout << label << " ";
      QueryParams q;
      // A negative entry means: that uniform limit with the elbow at a quarter of it.
      q.limits = Eigen::VectorXd::Constant(4, std::abs(limit));
      if (limit < 0) {
        q.limits[3] = std::abs(limit) / 4;
        std::cout << "(elbow " << q.limits[3] << ") ";
      }
      const auto t1 = std::chrono::steady_clock::now();
      absl::StatusOr<RecoveryPlan> plan = planner.Plan(start, std::nullopt, standing, q);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      if (!plan.ok()) {
        std::cout << limit << " Nm: error " << plan.status() << "\n";
        continue;
      }
      std::cout << limit << " Nm: " << (plan->feasible ? "feasible" : "infeasible: " + plan->reason)
                << " in " << ms << " ms, " << plan->waypoints.size() << " waypoints\n";
      for (ContactState s : plan->states) std::cout << "   " << StateName(s, names) << "\n";
      if (plan->feasible) {
        std::cout << "   peak torque ratio per joint:";
        for (int j = 0; j < plan->peak_ratio.size(); ++j)
          std::cout << " " << model.joints()[j].name << " " << plan->peak_ratio[j];
        std::cout << "; length " << plan->length << " m, " << plan->exact_checks
                  << " exact checks\n";
      }
    }
  return 0;
}
