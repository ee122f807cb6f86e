#include "sim/replayer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/pim/recovery_query.h"
#include "sim/mjcf.h"
#include "sim/step_size.h"

namespace foothold::sim {

Replayer::Replayer(const robot::RobotModel& model, const geometry::Surface& ground,
                   const std::vector<pim::Waypoint>& waypoints,
                   const Eigen::VectorXd& torque_limits, const pim::StandingGoal& standing,
                   const ReplayOptions& options, MujocoModel& sim)
    : model_(model),
      ground_(ground),
      waypoints_(waypoints),
      limits_(torque_limits),
      standing_(standing),
      options_(options),
      m_(sim.mutable_model()),
      d_(sim.data()),
      schedule_(model, waypoints, options.schedule),
      points_(model),
      simulated_(model, waypoints[0].q),
      planned_(model, waypoints[0].q),
      watch_(model, options.merge_gap) {}

absl::Status Replayer::Bind() {
  auto missing = [](const std::string& name) {
    return absl::InternalError(
        absl::StrCat("the MuJoCo model lacks '", name, "' or has it in another place"));
  };
  // qpos and qvel are q and its rate, entry by entry.
  if (m_->nq != model_.num_dofs() || m_->nv != model_.num_dofs())
    return missing("exactly the robot's dofs");
  const std::vector<std::string> base = {"base:x", "base:z", "base:pitch"};
  for (int i = 0; i < model_.num_dofs(); ++i) {
    const std::string name =
        i < robot::kBaseDofs ? base[i] : JointName(model_.joints()[i - robot::kBaseDofs].name);
    const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (j < 0 || m_->jnt_qposadr[j] != i || m_->jnt_dofadr[j] != i) return missing(name);
  }
  for (const robot::Joint& joint : model_.joints()) {
    actuator_.push_back(mj_name2id(m_, mjOBJ_ACTUATOR, MotorName(joint.name).c_str()));
    if (actuator_.back() < 0) return missing(MotorName(joint.name));
  }
  geom_contact_.assign(m_->ngeom, -1);
  geom_link_.assign(m_->ngeom, -1);
  geom_ground_.assign(m_->ngeom, false);
  for (int c = 0; c < model_.num_contacts(); ++c) {
    const std::string name = PointName(model_.contacts()[c].name);
    const int g = mj_name2id(m_, mjOBJ_GEOM, name.c_str());
    if (g < 0) return missing(name);
    geom_contact_[g] = c;
  }
  for (int l = 0; l < model_.num_links(); ++l) {
    const std::string name = LinkBodyName(model_.links()[l].name);
    const int body = mj_name2id(m_, mjOBJ_BODY, name.c_str());
    if (body < 0) return missing(name);
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] == body && geom_contact_[g] < 0) geom_link_[g] = l;
    }
  }
  // Everything that is not the robot is ground.
  for (int g = 0; g < m_->ngeom; ++g) geom_ground_[g] = geom_contact_[g] < 0 && geom_link_[g] < 0;
  return absl::OkStatus();
}

absl::Status Replayer::Start() {
  absl::StatusOr<double> inertia =
      SmallestJointInertia(m_, d_, waypoints_, robot::kBaseDofs, options_.stop);
  if (!inertia.ok()) return inertia.status();
  report_.smallest_joint_inertia = *inertia;
  m_->opt.timestep = report_.timestep =
      StableTimestep(options_.mjcf.timestep, options_.kd, report_.smallest_joint_inertia);
  mj_resetData(m_, d_);
  for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = waypoints_[0].q[i];
  mj_forward(m_, d_);
  report_.peak_torque = report_.peak_torque_in_plan = Eigen::VectorXd::Zero(model_.num_joints());
  report_.torque_limits = limits_;
  report_.waypoint_times = schedule_.waypoint_times();
  report_.plan_start = schedule_.plan_start();
  report_.plan_end = schedule_.plan_end();
  report_.worst = report_.worst_in_plan = Deviation{0.0, points_.names().front(), 0.0, 0};
  return absl::OkStatus();
}

void Replayer::Control(const Target& target) {
  for (int j = 0; j < model_.num_joints(); ++j) {
    const int i = robot::kBaseDofs + j;
    const double tau = target.torque[j] + options_.kp * (target.q[i] - d_->qpos[i]) +
                       options_.kd * (target.qd[i] - d_->qvel[i]);
    d_->ctrl[actuator_[j]] = std::clamp(tau, -limits_[j], limits_[j]);
  }
}

Replayer::Touch Replayer::Touching() const {
  Touch out;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if (geom_ground_[c.geom1] == geom_ground_[c.geom2]) continue;
    const int g = geom_ground_[c.geom1] ? c.geom2 : c.geom1;
    if (geom_contact_[g] >= 0) out.points = pim::With(out.points, geom_contact_[g]);
    if (geom_link_[g] >= 0) out.links |= std::uint64_t{1} << geom_link_[g];
  }
  return out;
}

absl::Status Replayer::CheckEngine(double t, int waypoint) const {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d_->warning[w].number == 0) continue;
    return absl::InternalError(absl::StrCat("MuJoCo: ", mju_warningText(w, d_->warning[w].lastinfo),
                                            " at t = ", t, " s (near waypoint ", waypoint,
                                            "); the replay cannot be trusted"));
  }
  return absl::OkStatus();
}

void Replayer::ObserveDeviation(double t, const Eigen::VectorXd& q, const Target& target) {
  planned_.Update(target.q);
  const std::vector<Eigen::Vector2d> simulated = points_.Positions(q),
                                     planned = points_.Positions(target.q);
  for (int p = 0; p < points_.size(); ++p) {
    const double off = (simulated[p] - planned[p]).norm();
    const std::string& name = points_.names()[p];
    if (off > report_.worst.distance) report_.worst = Deviation{off, name, t, target.waypoint};
    if (off > report_.worst_in_plan.distance && t <= schedule_.plan_end()) {
      report_.worst_in_plan = Deviation{off, name, t, target.waypoint};
    }
  }
}

void Replayer::ObserveFall(double t, int waypoint) {
  const double gap = simulated_.CenterOfMass().y() - planned_.CenterOfMass().y();
  if (!report_.aborted && std::abs(gap) > options_.abort_com_height_deviation) {
    report_.aborted = true;
    report_.fall = Deviation{gap, "centre of mass", t, waypoint};
  }
}

void Replayer::ObserveStanding(double t, const Eigen::VectorXd& q, const Touch& touch) {
  const bool standing = pim::UprightAndHigh(model_, ground_, standing_, q) && touch.points != 0 &&
                        (touch.points & ~standing_.feet) == 0 && touch.links == 0;
  if (!holding_seen_) report_.stays_standing = true;
  holding_seen_ = true;
  report_.ends_standing = standing;
  if (!standing && report_.stays_standing) {
    report_.stays_standing = false;
    report_.first_not_standing = t;
  }
}

void Replayer::Observe(double t, const Eigen::VectorXd& q, const Target& target, bool stepped,
                       bool sample) {
  simulated_.Update(q);
  ObserveDeviation(t, q, target);
  ObserveFall(t, target.waypoint);
  const Touch touch = Touching();
  // A contact may touch if it is in play, or near the ground in the plan (asked only of those
  // that touch off the state: distances to a long profile are the costly part of a step).
  pim::ContactState may_touch = target.planned;
  for (int c = 0; c < model_.num_contacts(); ++c) {
    if (pim::Has(touch.points & ~target.planned, c) &&
        ground_.SignedDistance(planned_.ContactPosition(c)) <= options_.contact_slack) {
      may_touch = pim::With(may_touch, c);
    }
  }
  watch_.Observe(t, target.waypoint, touch.points, touch.links, target.loaded, may_touch);
  if (target.holding) ObserveStanding(t, q, touch);
  if (stepped) {
    for (int j = 0; j < model_.num_joints(); ++j) {
      const double applied = std::abs(d_->actuator_force[actuator_[j]]);
      report_.peak_torque[j] = std::max(report_.peak_torque[j], applied);
      if (t <= schedule_.plan_end())
        report_.peak_torque_in_plan[j] = std::max(report_.peak_torque_in_plan[j], applied);
    }
  }
  if (sample) report_.samples.push_back({t, q, target.q});
}

absl::Status Replayer::Run() {
  if (absl::Status started = Start(); !started.ok()) return started;
  const double dt = m_->opt.timestep;
  const long steps = std::lround(schedule_.end() / dt);
  const long sample_every = std::max(1L, std::lround(1.0 / (options_.sample_rate * dt)));
  // Polled by steps, not simulated time: the step shrinks for light links (sim/step_size.h),
  // and 0.1 simulated s at the shortest steps was 50-100 ms of a cancelled call's thread.
  constexpr long kPollEvery = 16;
  Target target;
  Eigen::VectorXd q(model_.num_dofs());
  long n = 0;
  for (; n < steps && !report_.aborted; ++n) {
    if (n % kPollEvery == 0) {
      if (absl::Status stop = options_.stop.Status("MuJoCo replay"); !stop.ok()) return stop;
    }
    const double t = n * dt;
    schedule_.At(t, target);
    for (int i = 0; i < m_->nq; ++i) q[i] = d_->qpos[i];
    Control(target);
    mj_step(m_, d_);  // contacts and forces of the state at t, then the step to t + dt
    if (absl::Status s = CheckEngine(t, target.waypoint); !s.ok()) return s;
    Observe(t, q, target, true, n % sample_every == 0);
  }
  // The final instant: its contacts, without stepping on.
  const double t_end = n * dt;
  mj_forward(m_, d_);
  schedule_.At(t_end, target);
  for (int i = 0; i < m_->nq; ++i) q[i] = d_->qpos[i];
  Observe(t_end, q, target, false, true);
  if (report_.aborted) report_.ends_standing = report_.stays_standing = false;
  report_.simulated_seconds = t_end;
  report_.off_plan = watch_.events();
  return CheckEngine(t_end, target.waypoint);
}

}  // namespace foothold::sim
