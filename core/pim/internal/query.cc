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

namespace {

// One query's workspace over a const planner (the map, the robot, the ground): the checkers
// under the query's limits and margin, the masked map, and what the steps below find. A step
// returns std::nullopt to go on, or the query's answer (a plan, feasible or not, or an error).
class PlanRun {
 public:
  using Answer = std::optional<absl::StatusOr<RecoveryPlan>>;

  PlanRun(const RecoveryPlanner& planner, const Eigen::VectorXd& limits, double margin,
          const StandingGoal& standing, const QueryParams& params)
      : planner_(planner),
        map_(planner.map()),
        surface_(planner.surface()),
        params_(params),
        limits_(limits),
        standing_(standing),
        poses_(planner.model(), planner.surface(), limits, margin),
        geometry_(planner.model()),
        motions_(poses_, ReachParams{params.resolution, 0.9, 10, false}),
        mask_(map_, poses_, {params.contact_change_cost, params.effort_weight}),
        steering_(mask_, motions_, geometry_, params.steer_candidates),
        stop_(params.stop),
        goal_cost_(map_.vertices().size(), kInf) {
    standing_.support_margin = margin;
    plan_.stability_margin = margin;
  }

  // The start, settled onto the ground (a state estimator's pose is never exact), steered onto
  // the map in its own contact state or after letting one contact go.
  Answer SteerStart(const Eigen::VectorXd& start_pose) {
    if (Answer answer = Settle(start_pose, "start", Failure::kStart, plan_.start_settle)) {
      return answer;
    }
    start_ = plan_.start_settle.q;
    start_state_ = plan_.start_settle.state;
    if (!TrySteer(start_, start_state_, /*forward=*/true, starts_)) SteerLettingOneGo();
    // A steering cut short by `stop` says nothing about feasibility.
    if (stop_.ShouldStop()) return stop_.Status("recovery query");
    if (!starts_.empty()) return std::nullopt;
    return Fail(Failure::kStart,
                absl::StrCat("start not steerable: no map vertex of contact state ",
                             StateName(start_state_, planner_.model().contact_names()),
                             " (or of a state with one contact let go) can be reached from the "
                             "start pose under these limits"));
  }

  // The goal set: the given goal pose steered onto the map, or every standing vertex.
  Answer ChooseGoal(const std::optional<Eigen::VectorXd>& goal_pose) {
    return goal_pose ? SteerGoal(*goal_pose) : StandingGoals();
  }

  // Search, unroll and densify; an edge that fails at the output's resolution is dropped from
  // the mask and the search repeated.
  absl::StatusOr<RecoveryPlan> SearchAndDensify() {
    const Connection& entry = starts_[0].second;
    for (int attempt = 0; attempt < 32; ++attempt) {
      if (stop_.ShouldStop()) return stop_.Status("recovery query");
      const std::optional<std::vector<int>> chain = CheapestPath(mask_, entry, goal_cost_, stop_);
      if (stop_.ShouldStop()) return stop_.Status("recovery query");
      if (!chain) {
        return Fail(
            Failure::kNoPath,
            "no path under these limits: the start connects to the map but no standing pose is "
            "reachable from it through poses and motions in equilibrium");
      }
      Densified dense = Densify(Unroll(*chain), poses_, geometry_, params_.resolution, stop_);
      switch (dense.outcome) {
        case Densified::Outcome::kStopped:
          return stop_.Status("recovery query");
        case Densified::Outcome::kEdgeFails:
          mask_.Reject(dense.failed_edge);
          continue;
        case Densified::Outcome::kStartFails:
          return Fail(Failure::kStart,
                      "start not steerable: the start pose fails its statics under these limits");
        case Densified::Outcome::kOk:
          break;
      }
      plan_.waypoints = std::move(dense.waypoints);
      plan_.feasible = true;
      plan_.failure = Failure::kNone;
      Summarize(poses_, limits_, plan_);
      plan_.exact_checks = mask_.exact_checks();
      return plan_;
    }
    return Fail(Failure::kNoPath,
                "no path under these limits: every candidate path failed its exact checks");
  }

 private:
  using Entries = std::vector<std::pair<double, Connection>>;  // (frame offset, connection)

  double Tolerance() const { return params_.settle_tolerance.value_or(kDefaultSettleTolerance); }

  // `pose` settled onto the ground as the query's `end` ("start" or "goal") into `settled`
  // (the plan's record of it); the query's answer when it cannot settle or does not rest.
  Answer Settle(const Eigen::VectorXd& pose, const char* end, Failure failure, Settled& settled) {
    absl::StatusOr<Settled> s = SettleOnGround(poses_, pose, Tolerance(), end);
    if (!s.ok()) return s.status();
    settled = *std::move(s);
    if (settled.rests) return std::nullopt;
    return Fail(failure, absl::StrCat(end, " not steerable: the ", end,
                                      " pose is not in equilibrium under these limits (",
                                      settled.reason, ")"));
  }

  RecoveryPlan Fail(Failure f, std::string reason) {
    plan_.feasible = false;
    plan_.failure = f;
    plan_.reason = std::move(reason);
    plan_.exact_checks = mask_.exact_checks();
    return plan_;
  }

  // Where pose q sits along a straight profile (the map stores poses modulo translation).
  double FrameOf(const Eigen::VectorXd& q, ContactState state) const {
    return map_.info().translation_invariant
               ? ArcLengths(poses_, q, state)[0] - AnchorHome(surface_)
               : 0.0;
  }

  bool TrySteer(const Eigen::VectorXd& q, ContactState state, bool forward, Entries& out) {
    const double offset = FrameOf(q, state);
    const Eigen::VectorXd canonical = TranslateAlong(surface_, q, -offset);
    if (std::optional<Connection> c = steering_.Steer(canonical, state, forward, stop_)) {
      out.emplace_back(offset, *std::move(c));
      return true;
    }
    return false;
  }

  // The contact is broken at the start, before anything moves.
  void SteerLettingOneGo() {
    for (int c : ActiveContacts(start_state_)) {
      const ContactState fewer = Without(start_state_, c);
      if (fewer == 0 || !poses_.Feasible(start_, fewer)) continue;
      if (!TrySteer(start_, fewer, /*forward=*/true, starts_)) continue;
      Connection& conn = starts_.back().second;
      conn.steps.insert(
          conn.steps.begin(),
          Step{TranslateAlong(surface_, start_, -starts_.back().first), fewer, {}, -1});
      conn.cost += params_.contact_change_cost;
      return;
    }
  }

  Answer SteerGoal(const Eigen::VectorXd& goal_pose) {
    Settled& settled = plan_.goal_settle.emplace();
    if (Answer answer = Settle(goal_pose, "goal", Failure::kGoal, settled)) return answer;
    goal_configuration_ = settled.q;
    TrySteer(*goal_configuration_, settled.state, /*forward=*/false, goals_);
    if (stop_.ShouldStop()) return stop_.Status("recovery query");
    if (goals_.empty()) {
      return Fail(Failure::kGoal, "goal not steerable: no map vertex connects to the goal pose");
    }
    goal_cost_[goals_[0].second.vertex] = goals_[0].second.cost;
    return std::nullopt;
  }

  Answer StandingGoals() {
    bool any = false, upright = false;
    for (int v : map_.VerticesIn(standing_.feet)) {
      if (!planner_.IsStanding(v, standing_)) continue;
      upright = true;
      if (mask_.VertexOk(v)) {
        goal_cost_[v] = 0.0;
        any = true;
      }
    }
    if (!upright) {
      return Fail(
          Failure::kGoal,
          absl::StrCat("goal not steerable: no pose of the map stands with the torso within ",
                       standing_.upright_tolerance * 180.0 / std::numbers::pi,
                       " degrees of upright on this ground "
                       "(a larger upright tolerance may find one)"));
    }
    if (!any) {
      return Fail(Failure::kGoal,
                  "goal not steerable: no standing pose of the map is in equilibrium "
                  "under these limits");
    }
    return std::nullopt;
  }

  // The steps of a map path in the absolute frame: start, steering, map edges, the goal's exit.
  std::vector<Step> Unroll(const std::vector<int>& chain) const {
    const Connection& entry = starts_[0].second;
    std::vector<Step> steps;
    double offset = starts_[0].first;
    steps.push_back({start_, start_state_, {}, -1});
    for (const Step& s : entry.steps)
      steps.push_back({TranslateAlong(surface_, s.q, offset), s.state, s.slide, -1});
    const Vertex& first = map_.vertices()[entry.vertex];
    steps.push_back({TranslateAlong(surface_, first.q, offset), first.state, {}, -1});
    for (int ei : chain) {
      const Edge& e = map_.edges()[ei];
      const Slide slide = MaskedMap::SlideOf(e);
      const ContactState state = map_.vertices()[e.from].state;
      if (slide.contacts) steps.back().slide = slide;  // it starts sliding from there
      for (const Eigen::VectorXd& q : e.path)
        steps.push_back({TranslateAlong(surface_, q, offset), state, slide, ei});
      offset += e.shift;
      const Vertex& to = map_.vertices()[e.to];
      steps.push_back({TranslateAlong(surface_, to.q, offset),
                       e.kind == EdgeKind::kSlide ? state : to.state, slide, ei});
    }
    if (goal_configuration_) {
      // On a straight profile the goal is reached translated to where the path arrives.
      for (const Step& s : goals_[0].second.steps)
        steps.push_back({TranslateAlong(surface_, s.q, offset), s.state, s.slide, -1});
      steps.push_back({TranslateAlong(surface_, *goal_configuration_, offset - goals_[0].first),
                       poses_.Touching(*goal_configuration_),
                       {},
                       -1});
    }
    return steps;
  }

  const RecoveryPlanner& planner_;
  const Roadmap& map_;
  const geometry::Surface& surface_;
  const QueryParams& params_;
  const Eigen::VectorXd limits_;
  StandingGoal standing_;
  // Everything below checks under the query's limits and margin.
  const PoseChecker poses_;
  const ContactGeometry geometry_;
  const MotionChecker motions_;
  MaskedMap mask_;
  Steering steering_;
  const Termination& stop_;
  RecoveryPlan plan_;
  Eigen::VectorXd start_;
  ContactState start_state_ = 0;
  Entries starts_, goals_;
  std::vector<double> goal_cost_;
  std::optional<Eigen::VectorXd> goal_configuration_;
};

}  // namespace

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
  PlanRun run(*this, limits, margin, standing_goal, params);
  if (PlanRun::Answer answer = run.SteerStart(start_pose)) return *std::move(answer);
  if (PlanRun::Answer answer = run.ChooseGoal(goal_pose)) return *std::move(answer);
  return run.SearchAndDensify();
}

}  // namespace foothold::pim
