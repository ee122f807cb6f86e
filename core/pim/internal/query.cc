#include "core/pim/internal/query.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/kinematics/kinematics.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/densify.h"
#include "core/pim/internal/masked_map.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/reachable.h"
#include "core/pim/internal/sampling.h"
#include "core/pim/internal/settle.h"
#include "core/pim/internal/standing.h"
#include "core/pim/internal/steering.h"
#include "core/statics/margin.h"

namespace foothold::pim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The caller's mistakes, not infeasibility: INVALID_ARGUMENT naming the field.
absl::Status ValidateQuery(const robot::RobotModel& model, const RecoveryMapInfo& info,
                           const Eigen::VectorXd& start,
                           const std::optional<Eigen::VectorXd>& goal_configuration,
                           const Eigen::VectorXd& limits, const QueryParams& params) {
  if (start.size() != model.num_dofs() || !start.allFinite()) {
    return absl::InvalidArgumentError(
        absl::StrCat("start: expected ", model.num_dofs(), " finite values (x, z, pitch, joints)"));
  }
  if (goal_configuration &&
      (goal_configuration->size() != model.num_dofs() || !goal_configuration->allFinite())) {
    return absl::InvalidArgumentError(
        absl::StrCat("goal: expected ", model.num_dofs(), " finite values"));
  }
  if (limits.size() != model.num_joints()) {
    return absl::InvalidArgumentError(
        absl::StrCat("torque limits: expected ", model.num_joints(), " values"));
  }
  for (int j = 0; j < model.num_joints(); ++j) {
    if (!(limits[j] >= 0.0) || limits[j] > info.build_limits[j] * (1.0 + 1e-12)) {
      return absl::InvalidArgumentError(
          absl::StrCat("torque limit of ", model.joints()[j].name,
                       " must be between 0 and the map's build limit ", info.build_limits[j],
                       " Nm, got ", limits[j]));
    }
  }
  if (!(params.resolution > 0.0) || !std::isfinite(params.resolution)) {
    return absl::InvalidArgumentError("resolution must be a positive number of metres");
  }
  if (params.stability_margin) {
    const double m = *params.stability_margin;
    if (!(m >= 0.0 && m <= statics::kMaxMargin)) {
      return absl::InvalidArgumentError(
          absl::StrCat("stability margin must be in [0, ", statics::kMaxMargin, "] m, got ", m));
    }
    if (m > info.stability_margin + 1e-12) {
      return absl::InvalidArgumentError(absl::StrCat(
          "stability margin ", m, " m is above the map's build margin ", info.stability_margin,
          " m (the map records what its poses need at that margin); build a map with a larger "
          "margin"));
    }
  }
  return absl::OkStatus();
}

// Dijkstra over the masked map from one entry vertex to the cheapest goal (vertex cost + exit
// cost); the map edges of the path in order, or nullopt.
// Polls `stop` every few hundred vertices; gives up with nullopt (the caller checks `stop`).
std::optional<std::vector<int>> CheapestPath(MaskedMap& mask, const Connection& entry,
                                             const std::vector<double>& goal_cost,
                                             const Termination& stop) {
  const Roadmap& map = mask.map();
  const int nv = static_cast<int>(map.vertices().size());
  std::vector<double> dist(nv, kInf);
  std::vector<int> via(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  if (mask.VertexOk(entry.vertex)) {
    dist[entry.vertex] = entry.cost;
    open.emplace(entry.cost, entry.vertex);
  }
  int reached = -1;
  double best = kInf;
  for (int popped = 0; !open.empty(); ++popped) {
    if (popped % 256 == 255 && stop.ShouldStop()) return std::nullopt;
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v]) continue;
    if (d >= best) break;
    if (goal_cost[v] < kInf && d + goal_cost[v] < best) {
      best = d + goal_cost[v];
      reached = v;
    }
    const auto [lo, hi] = map.OutEdges(v);
    for (int ei = lo; ei < hi; ++ei) {
      const Edge& e = map.edges()[ei];
      const double nd = d + mask.EdgeCost(e);
      if (nd >= dist[e.to]) continue;
      if (!mask.VertexOk(e.to) || !mask.EdgeOk(ei)) continue;
      dist[e.to] = nd;
      via[e.to] = ei;
      open.emplace(nd, e.to);
    }
  }
  if (reached < 0) return std::nullopt;
  std::vector<int> chain;
  for (int v = reached; via[v] >= 0; v = map.edges()[via[v]].from) chain.push_back(via[v]);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace

RecoveryPlanner::RecoveryPlanner(const Roadmap& map, const robot::RobotModel& model,
                                 const geometry::Surface& surface)
    : map_(&map), model_(&model), surface_(&surface) {}

bool RecoveryPlanner::IsStanding(int v, const StandingGoal& standing) const {
  const Vertex& x = map_->vertices()[v];
  return x.state == standing.feet && UprightAndHigh(*model_, *surface_, standing, x.q) &&
         CentredOverFeet(*model_, standing, x.q);
}

absl::StatusOr<RecoveryPlan> RecoveryPlanner::Plan(const Eigen::VectorXd& start_pose,
                                                   const std::optional<Eigen::VectorXd>& goal_pose,
                                                   const StandingGoal& standing_goal,
                                                   const QueryParams& params) const {
  const RecoveryMapInfo& info = map_->info();
  const Eigen::VectorXd limits = params.limits.size() == 0 ? info.build_limits : params.limits;
  if (absl::Status valid = ValidateQuery(*model_, info, start_pose, goal_pose, limits, params);
      !valid.ok()) {
    return valid;
  }
  const double margin = params.stability_margin.value_or(info.stability_margin);
  StandingGoal standing = standing_goal;
  standing.support_margin = margin;
  // Everything below checks under the query's limits and margin.
  const PoseChecker poses(*model_, *surface_, limits, margin);
  const ContactGeometry geometry(*model_);
  const MotionChecker motions(poses, ReachParams{params.resolution, 0.9, 10, false});
  MaskedMap mask(*map_, poses, {params.contact_change_cost, params.effort_weight});
  Steering steering(mask, motions, geometry, params.steer_candidates);
  const Termination& stop = params.stop;

  RecoveryPlan plan;
  plan.stability_margin = margin;
  auto fail = [&](Failure f, std::string reason) {
    plan.feasible = false;
    plan.failure = f;
    plan.reason = std::move(reason);
    plan.exact_checks = mask.exact_checks();
    return plan;
  };

  // The start, settled onto the ground (a state estimator's pose is never exact): its contact
  // state and its equilibrium with the margin.
  const double tolerance = params.settle_tolerance.value_or(kDefaultSettleTolerance);
  absl::StatusOr<Settled> settled_start = SettleOnGround(poses, start_pose, tolerance, "start");
  if (!settled_start.ok()) return settled_start.status();
  plan.start_settle = *settled_start;
  if (!settled_start->rests) {
    return fail(Failure::kStart,
                absl::StrCat("start not steerable: the start pose is not in equilibrium "
                             "under these limits (",
                             settled_start->reason, ")"));
  }
  const Eigen::VectorXd& start = settled_start->q;
  const ContactState start_state = settled_start->state;
  std::string why;
  auto frame_of = [&](const Eigen::VectorXd& q, ContactState state) {
    return info.translation_invariant ? ArcLengths(poses, q, state)[0] - AnchorHome(*surface_)
                                      : 0.0;
  };

  // Steer the start onto the map in its own state, or after breaking one contact.
  std::vector<std::pair<double, Connection>> starts;  // (frame offset, connection)
  auto try_steer = [&](const Eigen::VectorXd& q, ContactState state, bool forward,
                       std::vector<std::pair<double, Connection>>& out) {
    const double offset = frame_of(q, state);
    const Eigen::VectorXd canonical = TranslateAlong(*surface_, q, -offset);
    if (std::optional<Connection> c = steering.Steer(canonical, state, forward, stop)) {
      out.emplace_back(offset, *std::move(c));
      return true;
    }
    return false;
  };
  if (!try_steer(start, start_state, true, starts)) {
    for (int c : ActiveContacts(start_state)) {
      const ContactState fewer = Without(start_state, c);
      if (fewer == 0 || !poses.Feasible(start, fewer)) continue;
      if (try_steer(start, fewer, true, starts)) {
        // The contact is broken at the start, before anything moves.
        Connection& conn = starts.back().second;
        conn.steps.insert(
            conn.steps.begin(),
            Step{TranslateAlong(*surface_, start, -starts.back().first), fewer, {}, -1});
        conn.cost += params.contact_change_cost;
        break;
      }
    }
  }
  // A steering cut short by `stop` says nothing about feasibility.
  if (stop.ShouldStop()) return stop.Status("recovery query");
  if (starts.empty()) {
    std::vector<std::string> names;
    for (const robot::ContactPoint& c : model_->contacts()) names.push_back(c.name);
    return fail(Failure::kStart,
                absl::StrCat("start not steerable: no map vertex of contact state ",
                             StateName(start_state, names),
                             " (or of a state with one contact "
                             "let go) can be reached from the start pose under these limits"));
  }

  // The goal set.
  std::vector<double> goal_cost(map_->vertices().size(), kInf);
  std::vector<std::pair<double, Connection>> goals;
  std::optional<Eigen::VectorXd> goal_configuration;
  if (goal_pose) {
    absl::StatusOr<Settled> settled_goal = SettleOnGround(poses, *goal_pose, tolerance, "goal");
    if (!settled_goal.ok()) return settled_goal.status();
    plan.goal_settle = *settled_goal;
    if (!settled_goal->rests) {
      return fail(Failure::kGoal,
                  absl::StrCat("goal not steerable: the goal pose is not in equilibrium "
                               "under these limits (",
                               settled_goal->reason, ")"));
    }
    goal_configuration = settled_goal->q;
    const ContactState goal_state = settled_goal->state;
    try_steer(*goal_configuration, goal_state, false, goals);
    if (stop.ShouldStop()) return stop.Status("recovery query");
    if (goals.empty())
      return fail(Failure::kGoal, "goal not steerable: no map vertex connects to the goal pose");
    goal_cost[goals[0].second.vertex] = goals[0].second.cost;
  } else {
    bool any = false, upright = false;
    for (int v : map_->VerticesIn(standing.feet)) {
      if (!IsStanding(v, standing)) continue;
      upright = true;
      if (mask.VertexOk(v)) {
        goal_cost[v] = 0.0;
        any = true;
      }
    }
    if (!upright) {
      return fail(
          Failure::kGoal,
          absl::StrCat("goal not steerable: no pose of the map stands with the torso within ",
                       standing.upright_tolerance * 180.0 / std::numbers::pi,
                       " degrees of upright on this ground "
                       "(a larger upright tolerance may find one)"));
    }
    if (!any) {
      return fail(Failure::kGoal,
                  "goal not steerable: no standing pose of the map is in equilibrium "
                  "under these limits");
    }
  }

  // Search, unroll and densify; an edge that fails at the output's resolution is dropped from
  // the mask and the search repeated.
  const Connection& entry = starts[0].second;
  for (int attempt = 0; attempt < 32; ++attempt) {
    if (stop.ShouldStop()) return stop.Status("recovery query");
    const std::optional<std::vector<int>> chain = CheapestPath(mask, entry, goal_cost, stop);
    if (stop.ShouldStop()) return stop.Status("recovery query");
    if (!chain) {
      return fail(
          Failure::kNoPath,
          "no path under these limits: the start connects to the map but no standing pose is "
          "reachable from it through poses and motions in equilibrium");
    }
    // The steps in the absolute frame: start, steering, map edges, the goal's exit.
    std::vector<Step> steps;
    double offset = starts[0].first;
    steps.push_back({start, start_state, {}, -1});
    for (const Step& s : entry.steps)
      steps.push_back({TranslateAlong(*surface_, s.q, offset), s.state, s.slide, -1});
    steps.push_back({TranslateAlong(*surface_, map_->vertices()[entry.vertex].q, offset),
                     map_->vertices()[entry.vertex].state,
                     {},
                     -1});
    for (int ei : *chain) {
      const Edge& e = map_->edges()[ei];
      const Slide slide = MaskedMap::SlideOf(e);
      const ContactState state = map_->vertices()[e.from].state;
      if (slide.contacts) steps.back().slide = slide;  // it starts sliding from there
      for (const Eigen::VectorXd& q : e.path)
        steps.push_back({TranslateAlong(*surface_, q, offset), state, slide, ei});
      offset += e.shift;
      const Vertex& to = map_->vertices()[e.to];
      steps.push_back({TranslateAlong(*surface_, to.q, offset),
                       e.kind == EdgeKind::kSlide ? state : to.state, slide, ei});
    }
    if (goal_configuration) {
      // On a straight profile the goal is reached translated to where the path arrives.
      const Connection& exit = goals[0].second;
      for (const Step& s : exit.steps)
        steps.push_back({TranslateAlong(*surface_, s.q, offset), s.state, s.slide, -1});
      steps.push_back({TranslateAlong(*surface_, *goal_configuration, offset - goals[0].first),
                       poses.Touching(*goal_configuration),
                       {},
                       -1});
    }

    Densified dense = Densify(steps, poses, geometry, params.resolution, stop);
    if (dense.outcome == Densified::Outcome::kStopped) return stop.Status("recovery query");
    if (dense.outcome == Densified::Outcome::kEdgeFails) {
      mask.Reject(dense.failed_edge);
      continue;
    }
    if (dense.outcome == Densified::Outcome::kStartFails) {
      return fail(Failure::kStart,
                  "start not steerable: the start pose fails its statics under these limits");
    }
    plan.waypoints = std::move(dense.waypoints);
    plan.feasible = true;
    plan.failure = Failure::kNone;
    Summarize(poses, limits, plan);
    plan.exact_checks = mask.exact_checks();
    return plan;
  }
  return fail(Failure::kNoPath,
              "no path under these limits: every candidate path failed its exact checks");
}

}  // namespace foothold::pim
