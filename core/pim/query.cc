#include "core/pim/query.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/ik/ik.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/builder.h"
#include "core/pim/placement.h"
#include "core/pim/pose_check.h"
#include "core/pim/reachable.h"
#include "core/pim/sampling.h"
#include "core/pim/standing.h"

namespace foothold::pim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSamePlace = 1e-6;  // m of arc length

// One checked pose of the motion, in the frame it is expressed in.
struct Step {
  Eigen::VectorXd q;
  ContactState state = 0;
  Slide slide;
  int edge = -1;  // the map edge it came from, -1 for steering
};

// A way onto (or off) the map: the poses from the query pose to a vertex, both excluded.
struct Connection {
  int vertex = -1;
  std::vector<Step> steps;
  double cost = 0.0;
};

std::vector<double> ArcLengths(const PoseChecker& poses, const Eigen::VectorXd& q, ContactState state) {
  const kinematics::Kinematics k(poses.model(), q);
  std::vector<double> s;
  for (int c : ActiveContacts(state)) s.push_back(poses.surface().ClosestPoint(k.ContactPosition(c)).s);
  return s;
}

class Search {
 public:
  Search(const Roadmap& map, const robot::RobotModel& model, const geometry::Surface& surface,
         const QueryParams& params, Eigen::VectorXd limits)
      : map_(map),
        params_(params),
        limits_(std::move(limits)),
        geometry_(model),
        poses_(model, surface, limits_),
        motions_(poses_, ReachParams{params.resolution, 0.9, 10, false}),
        vertex_ok_(map.vertices().size(), -1),
        edge_ok_(map.edges().size(), -1) {}

  const PoseChecker& poses() const { return poses_; }
  int exact_checks() const { return exact_checks_; }

  bool DeadlinePassed() const {
    return params_.deadline && std::chrono::steady_clock::now() > *params_.deadline;
  }

  bool VertexOk(int v) {
    if (vertex_ok_[v] < 0) {
      const Vertex& x = map_.vertices()[v];
      const MaskVerdict verdict = Classify(x.need, limits_, map_.info().build_limits);
      bool ok = verdict == MaskVerdict::kFeasible;
      if (verdict == MaskVerdict::kCheck) {
        ++exact_checks_;
        ok = poses_.FeasibleUnder(x.q, x.state, limits_);
      }
      vertex_ok_[v] = ok;
    }
    return vertex_ok_[v] == 1;
  }

  static Slide SlideOf(const Edge& e) {
    return e.kind == EdgeKind::kSlide ? Slide{e.sliding, e.direction} : Slide{};
  }

  bool EdgeOk(int index) {
    if (edge_ok_[index] < 0) {
      const Edge& e = map_.edges()[index];
      const MaskVerdict verdict = Classify(e.need, limits_, map_.info().build_limits);
      bool ok = verdict == MaskVerdict::kFeasible;
      if (verdict == MaskVerdict::kCheck) {
        ++exact_checks_;
        ok = ExactEdge(e);
      }
      edge_ok_[index] = ok;
    }
    return edge_ok_[index] == 1;
  }

  void Reject(int edge) { edge_ok_[edge] = 0; }

  double EdgeCost(const Edge& e) const {
    double ratio = 0.0;
    for (int j = 0; j < limits_.size(); ++j) {
      ratio = std::max(ratio, e.need.sufficient[j] / std::max(limits_[j], 1e-9));
    }
    const bool change = e.kind == EdgeKind::kMake || e.kind == EdgeKind::kBreak;
    return e.travel + (change ? params_.contact_change_cost : 0.0) +
           params_.effort_weight * e.travel * std::min(ratio, 10.0);
  }

  // Steering (thesis 3.3) from pose q in `state` onto a vertex of that state. Forward: the
  // motion goes from q to the vertex; backward: from the vertex to q (slides checked that way).
  std::optional<Connection> Steer(const Eigen::VectorXd& q, ContactState state, bool forward) {
    const std::vector<int>& candidates = map_.VerticesIn(state);
    std::vector<std::pair<double, int>> nearest;
    for (int v : candidates) nearest.emplace_back(poses_.Travel(q, map_.vertices()[v].q), v);
    std::sort(nearest.begin(), nearest.end());
    int tried = 0;
    for (const auto& [distance, v] : nearest) {
      if (tried >= params_.steer_candidates || DeadlinePassed()) break;
      if (!VertexOk(v)) continue;
      ++tried;
      std::optional<Connection> c = SteerTo(q, state, v, forward);
      if (c) return c;
    }
    return std::nullopt;
  }

 private:
  bool ExactEdge(const Edge& e) {
    const Vertex& from = map_.vertices()[e.from];
    const Vertex& to = map_.vertices()[e.to];
    if (e.kind == EdgeKind::kMake || e.kind == EdgeKind::kBreak) {
      // The same pose in both states; the load moves between them (convex in between).
      const Eigen::VectorXd q = TranslateAlong(poses_.surface(), to.q, e.shift);
      return poses_.FeasibleUnder(from.q, from.state, limits_) &&
             poses_.FeasibleUnder(q, to.state, limits_);
    }
    const Slide slide = SlideOf(e);
    if (!poses_.FeasibleUnder(from.q, from.state, limits_, slide)) return false;
    for (const Eigen::VectorXd& q : e.path) {
      if (!poses_.FeasibleUnder(q, from.state, limits_, slide)) return false;
    }
    return poses_.FeasibleUnder(TranslateAlong(poses_.surface(), to.q, e.shift), from.state, limits_, slide);
  }

  std::optional<Connection> SteerTo(const Eigen::VectorXd& q, ContactState state, int v, bool forward) {
    const Vertex& target = map_.vertices()[v];
    const Placement goal = PlacementAt(state, ArcLengths(poses_, target.q, state), geometry_);
    Placement here = PlacementAt(state, ArcLengths(poses_, q, state), geometry_);
    for (std::size_t i = 0; i < here.contacts.size(); ++i) {
      if (here.side[i] != goal.side[i] || here.parent[i] != goal.parent[i]) return std::nullopt;
    }
    Connection out;
    out.vertex = v;
    Eigen::VectorXd current = q;
    auto append = [&](const Placement& a, const Placement& b, const Eigen::VectorXd& qa,
                      const Eigen::VectorXd& qb, Slide slide) -> bool {
      Motion motion;
      const bool ok = forward ? motions_.Reachable(a, b, qa, qb, slide, &motion)
                              : motions_.Reachable(b, a, qb, qa, slide.Reversed(), &motion);
      if (!ok) return false;
      if (!forward) std::reverse(motion.path.begin(), motion.path.end());
      const Slide used = forward ? slide : slide.Reversed();
      for (Eigen::VectorXd& p : motion.path) out.steps.push_back({std::move(p), state, used, -1});
      out.cost += motion.travel;
      return true;
    };
    // Slide the free contacts onto the vertex's placement one at a time.
    for (std::size_t i = 0; i < here.contacts.size(); ++i) {
      if (here.parent[i] >= 0 || std::abs(here.s[i] - goal.s[i]) <= kSamePlace) continue;
      Placement next = here;
      next.s[i] = goal.s[i];
      bool placed = true;
      for (std::size_t j = i + 1; j < next.contacts.size(); ++j) {
        if (next.parent[j] < 0) continue;
        const std::optional<double> s =
            ChordPoint(poses_.surface(), next.s[next.parent[j]], next.chord[j], next.side[j]);
        if (!s) placed = false;
        else next.s[j] = *s;
      }
      if (!placed) return std::nullopt;
      const ik::IkResult ik = ik::SolveIkOnSurface(poses_.model(), poses_.surface(), next.Targets(), current);
      if (!ik.converged || !poses_.Feasible(ik.q, state)) return std::nullopt;
      const Slide slide{MovingGroup(here, static_cast<int>(i)), next.s[i] > here.s[i] ? 1 : -1};
      if (!append(here, next, current, ik.q, slide)) return std::nullopt;
      out.steps.push_back({ik.q, state, slide, -1});
      current = ik.q;
      here = next;
    }
    // Then the posture change at fixed contacts.
    if (!append(here, goal, current, target.q, {})) return std::nullopt;
    return out;
  }

  const Roadmap& map_;
  const QueryParams& params_;
  const Eigen::VectorXd limits_;
  const ContactGeometry geometry_;
  const PoseChecker poses_;
  const MotionChecker motions_;
  std::vector<std::int8_t> vertex_ok_;
  std::vector<std::int8_t> edge_ok_;
  int exact_checks_ = 0;
};


}  // namespace

absl::StatusOr<StandingGoal> StandingFor(const robot::RobotModel& model) {
  const std::optional<int> heel = model.FindContact("heel"), toe = model.FindContact("toe");
  const std::optional<int> hip = model.FindContact("hip");
  const std::optional<int> torso = model.FindLink("torso");
  if (!heel || !toe || !hip || !torso) {
    return absl::FailedPreconditionError(absl::StrCat(
        "robot ", model.name(), " has no standing goal: it needs contacts heel, toe and hip and a link "
        "torso; give a goal configuration instead"));
  }
  StandingGoal g;
  g.feet = With(With(0, *heel), *toe);
  g.upright_link = *torso;
  g.height_point = *hip;
  return g;
}

RecoveryPlanner::RecoveryPlanner(const Roadmap& map, const robot::RobotModel& model,
                                 const geometry::Surface& surface)
    : map_(&map), model_(&model), surface_(&surface) {}

bool RecoveryPlanner::IsStanding(int v, const StandingGoal& standing) const {
  const Vertex& x = map_->vertices()[v];
  return x.state == standing.feet && UprightAndHigh(*model_, *surface_, standing, x.q);
}

absl::StatusOr<RecoveryPlan> RecoveryPlanner::Plan(
    const Eigen::VectorXd& start, const std::optional<Eigen::VectorXd>& goal_configuration,
    const StandingGoal& standing, const QueryParams& params) const {
  const RoadmapInfo& info = map_->info();
  const int nj = model_->num_joints();
  // Validate the request: these are the caller's mistakes, not infeasibility.
  if (start.size() != model_->num_dofs() || !start.allFinite()) {
    return absl::InvalidArgumentError(absl::StrCat("start: expected ", model_->num_dofs(),
                                                   " finite values (x, z, pitch, joints)"));
  }
  if (goal_configuration && (goal_configuration->size() != model_->num_dofs() || !goal_configuration->allFinite())) {
    return absl::InvalidArgumentError(absl::StrCat("goal: expected ", model_->num_dofs(), " finite values"));
  }
  Eigen::VectorXd limits = params.limits.size() == 0 ? info.build_limits : params.limits;
  if (limits.size() != nj) {
    return absl::InvalidArgumentError(absl::StrCat("torque limits: expected ", nj, " values"));
  }
  for (int j = 0; j < nj; ++j) {
    if (!(limits[j] >= 0.0) || limits[j] > info.build_limits[j] * (1.0 + 1e-12)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "torque limit of ", model_->joints()[j].name, " must be between 0 and the map's build limit ",
          info.build_limits[j], " Nm, got ", limits[j]));
    }
  }
  if (!(params.resolution > 0.0) || !std::isfinite(params.resolution)) {
    return absl::InvalidArgumentError("resolution must be a positive number of metres");
  }

  Search search(*map_, *model_, *surface_, params, limits);
  const PoseChecker& poses = search.poses();
  RecoveryPlan plan;
  auto fail = [&](Failure f, std::string reason) {
    plan.feasible = false;
    plan.failure = f;
    plan.reason = std::move(reason);
    plan.exact_checks = search.exact_checks();
    return plan;
  };

  // The start: its contact state, its frame on a straight profile, and its equilibrium.
  const ContactState start_state = poses.Touching(start);
  if (start_state == 0) return absl::InvalidArgumentError("start: no contact point touches the ground");
  {
    const kinematics::Kinematics k(*model_, start);
    const std::string geometry = poses.CheckGeometry(k, start_state);
    if (!geometry.empty()) return absl::InvalidArgumentError(absl::StrCat("start: ", geometry));
  }
  std::string why;
  if (!poses.Feasible(start, start_state, {}, nullptr, &why)) {
    return fail(Failure::kStart, absl::StrCat("start not steerable: the start pose is not in equilibrium "
                                              "under these limits (", why, ")"));
  }
  auto frame_of = [&](const Eigen::VectorXd& q, ContactState state) {
    return info.translation_invariant ? ArcLengths(poses, q, state)[0] - AnchorHome(*surface_) : 0.0;
  };

  // Steer the start onto the map in its own state, or after breaking one contact.
  std::vector<std::pair<double, Connection>> starts;  // (frame offset, connection)
  auto try_steer = [&](const Eigen::VectorXd& q, ContactState state, bool forward,
                       std::vector<std::pair<double, Connection>>& out) {
    const double offset = frame_of(q, state);
    const Eigen::VectorXd canonical = TranslateAlong(*surface_, q, -offset);
    if (std::optional<Connection> c = search.Steer(canonical, state, forward)) {
      out.emplace_back(offset, *std::move(c));
      return true;
    }
    return false;
  };
  if (!try_steer(start, start_state, true, starts)) {
    for (int c : ActiveContacts(start_state)) {
      const ContactState fewer = Without(start_state, c);
      if (fewer == 0 || !poses.Feasible(start, fewer)) continue;
      const std::size_t before = starts.size();
      if (try_steer(start, fewer, true, starts)) {
        // The contact is broken at the start, before anything moves.
        Connection& conn = starts.back().second;
        conn.steps.insert(conn.steps.begin(), Step{TranslateAlong(*surface_, start, -starts.back().first), fewer, {}, -1});
        conn.cost += params.contact_change_cost;
      }
      if (starts.size() > before) break;
    }
  }
  if (starts.empty()) {
    return fail(Failure::kStart, absl::StrCat("start not steerable: no map vertex of contact state ",
                                              StateName(start_state, {}), " (or of a state with one contact "
                                              "broken) can be reached from the start pose under these limits"));
  }

  // The goal set.
  std::vector<double> goal_cost(map_->vertices().size(), kInf);
  std::vector<std::pair<double, Connection>> goals;
  if (goal_configuration) {
    const ContactState goal_state = poses.Touching(*goal_configuration);
    if (goal_state == 0) return absl::InvalidArgumentError("goal: no contact point touches the ground");
    if (!poses.Feasible(*goal_configuration, goal_state, {}, nullptr, &why)) {
      return fail(Failure::kGoal, absl::StrCat("goal not steerable: the goal pose is not in equilibrium "
                                               "under these limits (", why, ")"));
    }
    try_steer(*goal_configuration, goal_state, false, goals);
    if (goals.empty()) return fail(Failure::kGoal, "goal not steerable: no map vertex connects to the goal pose");
    goal_cost[goals[0].second.vertex] = goals[0].second.cost;
  } else {
    bool any = false;
    for (int v : map_->VerticesIn(standing.feet)) {
      if (IsStanding(v, standing) && search.VertexOk(v)) {
        goal_cost[v] = 0.0;
        any = true;
      }
    }
    if (!any) {
      return fail(Failure::kGoal, "goal not steerable: no standing pose of the map is in equilibrium "
                                  "under these limits");
    }
  }

  // Dijkstra over the masked map; an edge that fails the output's exact checks is dropped and
  // the search repeated.
  const int nv = static_cast<int>(map_->vertices().size());
  for (int attempt = 0; attempt < 32; ++attempt) {
    if (search.DeadlinePassed()) return absl::DeadlineExceededError("recovery query deadline exceeded");
    std::vector<double> dist(nv, kInf);
    std::vector<int> via(nv, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    const Connection& entry = starts[0].second;
    if (search.VertexOk(entry.vertex)) {
      dist[entry.vertex] = entry.cost;
      open.emplace(entry.cost, entry.vertex);
    }
    int reached = -1;
    double best = kInf;
    while (!open.empty()) {
      const auto [d, v] = open.top();
      open.pop();
      if (d > dist[v]) continue;
      if (d >= best) break;
      if (goal_cost[v] < kInf && d + goal_cost[v] < best) {
        best = d + goal_cost[v];
        reached = v;
      }
      const auto [lo, hi] = map_->OutEdges(v);
      for (int ei = lo; ei < hi; ++ei) {
        const Edge& e = map_->edges()[ei];
        const double nd = d + search.EdgeCost(e);
        if (nd >= dist[e.to]) continue;
        if (!search.VertexOk(e.to) || !search.EdgeOk(ei)) continue;
        dist[e.to] = nd;
        via[e.to] = ei;
        open.emplace(nd, e.to);
      }
    }
    if (reached < 0) {
      return fail(Failure::kNoPath, absl::StrCat(
          "no path under these limits: the start connects to the map but no standing pose is reachable "
          "from it through poses and motions in equilibrium (", search.exact_checks(), " exact checks)"));
    }

    // Unroll into checked steps in the absolute frame.
    std::vector<int> chain;
    for (int v = reached; via[v] >= 0; v = map_->edges()[via[v]].from) chain.push_back(via[v]);
    std::reverse(chain.begin(), chain.end());
    std::vector<Step> steps;
    double offset = starts[0].first;
    steps.push_back({start, start_state, {}, -1});
    for (const Step& s : entry.steps) steps.push_back({TranslateAlong(*surface_, s.q, offset), s.state, s.slide, -1});
    steps.push_back({TranslateAlong(*surface_, map_->vertices()[entry.vertex].q, offset),
                     map_->vertices()[entry.vertex].state, {}, -1});
    for (int ei : chain) {
      const Edge& e = map_->edges()[ei];
      const Slide slide = search.SlideOf(e);
      const ContactState state = map_->vertices()[e.from].state;
      if (slide.contacts) steps.back().slide = slide;  // it starts sliding from there
      for (const Eigen::VectorXd& q : e.path) steps.push_back({TranslateAlong(*surface_, q, offset), state, slide, ei});
      offset += e.shift;
      const Vertex& to = map_->vertices()[e.to];
      steps.push_back({TranslateAlong(*surface_, to.q, offset), e.kind == EdgeKind::kSlide ? state : to.state,
                       slide, ei});
    }
    if (goal_configuration) {
      // On a straight profile the goal is reached translated to where the path arrives.
      const Connection& exit = goals[0].second;
      for (const Step& s : exit.steps) steps.push_back({TranslateAlong(*surface_, s.q, offset), s.state, s.slide, -1});
      steps.push_back({TranslateAlong(*surface_, *goal_configuration, offset - goals[0].first),
                       poses.Touching(*goal_configuration), {}, -1});
    }

    // Densify and solve the statics of every waypoint under the query's limits.
    const MotionChecker dense(poses, ReachParams{params.resolution, 0.9, 12, false});
    ContactGeometry geometry(*model_);
    plan.waypoints.clear();
    int failed_edge = -2;
    auto add_waypoint = [&](const Step& s) -> bool {
      const statics::EquilibriumResult eq = poses.Solve(s.q, s.state, limits, s.slide);
      if (!eq.feasible) return false;
      Waypoint w;
      w.q = s.q;
      w.state = s.state;
      w.torque = eq.torque;
      w.contacts = ActiveContacts(s.state);
      w.forces = eq.forces;
      w.torque_ratio = eq.max_torque_ratio;
      plan.waypoints.push_back(std::move(w));
      return true;
    };
    if (!add_waypoint(steps[0])) failed_edge = -1;
    for (std::size_t i = 1; i < steps.size() && failed_edge == -2; ++i) {
      const Step& a = steps[i - 1];
      const Step& b = steps[i];
      if (a.state == b.state && poses.Travel(a.q, b.q) > params.resolution) {
        Motion motion;
        const Placement pa = PlacementAt(a.state, ArcLengths(poses, a.q, a.state), geometry);
        const Placement pb = PlacementAt(a.state, ArcLengths(poses, b.q, a.state), geometry);
        if (!dense.Reachable(pa, pb, a.q, b.q, b.slide, &motion)) {
          failed_edge = b.edge;
          break;
        }
        for (const Eigen::VectorXd& q : motion.path) {
          if (!add_waypoint({q, a.state, b.slide, b.edge})) {
            failed_edge = b.edge;
            break;
          }
        }
        if (failed_edge != -2) break;
      }
      if (!add_waypoint(b)) failed_edge = b.edge;
    }
    if (failed_edge >= 0) {
      search.Reject(failed_edge);
      continue;
    }
    if (failed_edge == -1) {
      return fail(Failure::kStart, "start not steerable: the start pose fails its statics under these limits");
    }

    plan.feasible = true;
    plan.failure = Failure::kNone;
    plan.states.clear();
    plan.contact_changes = 0;
    plan.length = 0.0;
    plan.peak_ratio = Eigen::VectorXd::Zero(nj);
    for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
      const Waypoint& w = plan.waypoints[i];
      if (plan.states.empty() || plan.states.back() != w.state) {
        if (!plan.states.empty()) ++plan.contact_changes;
        plan.states.push_back(w.state);
      }
      if (i > 0) plan.length += poses.Travel(plan.waypoints[i - 1].q, w.q);
      for (int j = 0; j < nj; ++j) {
        const double r = limits[j] > 0.0 ? std::abs(w.torque[j]) / limits[j] : (w.torque[j] == 0.0 ? 0.0 : kInf);
        plan.peak_ratio[j] = std::max(plan.peak_ratio[j], r);
      }
    }
    plan.exact_checks = search.exact_checks();
    return plan;
  }
  return fail(Failure::kNoPath, "no path under these limits: every candidate path failed its exact checks");
}

}  // namespace foothold::pim
