#include "server/recovery_kind.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/pim/recovery_map.h"
#include "core/statics/margin.h"
#include "server/fmt_absl.h"
#include "server/validate.h"

namespace foothold::server::recovery_kind {
namespace {

// The core's build parameters for a spec (shared by the check and the build).
pim::RecoveryMapParams BuildParams(const storage::RecoverySpec& spec, const robot::RobotModel& m) {
  pim::RecoveryMapParams params;
  params.lattice_step = spec.lattice_step;
  params.coarsest_step = spec.coarsest_step;
  params.seed = spec.seed;
  params.stability_margin = spec.stability_margin;
  params.build_limits = m.torque_limits();
  for (int j = 0; j < m.num_joints(); ++j) {
    auto it = spec.build_limits.find(m.joints()[j].name);
    if (it != spec.build_limits.end()) params.build_limits[j] = it->second;
  }
  return params;
}

pim::RecoveryBuildOptions BuildOptions(const BuildControl& control) {
  pim::RecoveryBuildOptions options;
  if (control.progress) {
    options.progress = [&control](double f, const std::string&) { control.progress(f); };
  }
  options.stop = control.stop;
  options.max_bytes = control.max_bytes;  // --map-max-mb holds the build, not only its estimate
  return options;
}

}  // namespace

absl::StatusOr<storage::RecoverySpec> SpecFromProto(const v1::RecoveryParams& params,
                                                    const KindInputs& inputs,
                                                    const MapLimits& limits) {
  if (absl::Status name = ValidateName("spec.recovery.robot", params.robot()); !name.ok()) {
    return name;
  }
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(params.robot());
  if (!model.ok()) return model.status();
  const geometry::Surface& surface = *inputs.surface;
  if (surface.num_loops() != 1 || surface.loops()[0].shape != geometry::LoopShape::kProfile) {
    return absl::InvalidArgumentError(fmt::format(
        "surface '{}' must be a single ground profile for a recovery map (it has {} loop(s){})",
        surface.name(), surface.num_loops(), surface.num_loops() == 1 ? ", a closed one" : ""));
  }
  storage::RecoverySpec spec;
  spec.robot = params.robot();
  if (params.has_lattice_step()) {
    const double step = params.lattice_step();
    if (!std::isfinite(step) || step < kMinStep || step > kMaxStep) {
      return absl::InvalidArgumentError(fmt::format(
          "spec.recovery.lattice_step must be in [{}, {}] m, got {}", kMinStep, kMaxStep, step));
    }
    spec.lattice_step = step;
  } else {
    spec.lattice_step = kDefaultStep;
  }
  for (const robot::Joint& j : (*model)->joints()) spec.build_limits[j.name] = j.torque_limit;
  for (const auto& [joint, limit] : params.build_limits()) {
    if (!(*model)->FindJoint(joint)) {
      return absl::InvalidArgumentError(fmt::format(
          "spec.recovery.build_limits: robot '{}' has no joint {}", spec.robot, Quote(joint)));
    }
    if (!(limit >= robot::kMinTorque && limit <= robot::kMaxTorque)) {
      return absl::InvalidArgumentError(
          fmt::format("spec.recovery.build_limits[{}] must be in [{}, {}] Nm, got {}", joint,
                      robot::kMinTorque, robot::kMaxTorque, limit));
    }
    spec.build_limits[joint] = limit;
  }
  if (params.has_coarsest_step() && params.coarsest_step() != 0.0) {
    const double coarsest = params.coarsest_step();
    if (!(coarsest >= 2.0 * spec.lattice_step && coarsest <= kMaxStep)) {  // false for NaN
      return absl::InvalidArgumentError(fmt::format(
          "spec.recovery.coarsest_step must be 0 (a regular lattice) or in [2 x lattice_step = "
          "{}, {}] m, got {}",
          2.0 * spec.lattice_step, kMaxStep, coarsest));
    }
    spec.coarsest_step = coarsest;
  }
  spec.seed = params.has_seed() ? params.seed() : 1;
  spec.stability_margin = statics::kDefaultMargin;
  if (params.has_stability_margin()) {
    const double m = params.stability_margin();
    if (!(m >= 0.0 && m <= statics::kMaxMargin)) {
      return absl::InvalidArgumentError(fmt::format(
          "spec.recovery.stability_margin must be in [0, {}] m, got {}", statics::kMaxMargin, m));
    }
    spec.stability_margin = m;
  }
  // Before any record exists: the rest of what a build would refuse (the limits' spread), and
  // a too-fine step or too large a robot with the size and time it could reach.
  absl::Status check = pim::RecoveryMap::Check(**model, surface, BuildParams(spec, **model),
                                               limits.max_bytes, limits.max_build_seconds);
  if (check.code() == absl::StatusCode::kResourceExhausted) {
    const bool slow = check.message().find("minute limit") != absl::string_view::npos;
    return absl::Status(check.code(),
                        fmt::format("spec.recovery.lattice_step: {}, or start footholdd with a "
                                    "larger {}",
                                    check.message(), slow ? "--map-max-minutes" : "--map-max-mb"));
  }
  if (!check.ok()) {
    return absl::InvalidArgumentError(fmt::format("spec.recovery: {}", check.message()));
  }
  return spec;
}

void SpecToProto(const storage::RecoverySpec& spec, v1::RecoveryParams* out) {
  out->set_robot(spec.robot);
  out->set_lattice_step(spec.lattice_step);
  for (const auto& [joint, limit] : spec.build_limits)
    (*out->mutable_build_limits())[joint] = limit;
  out->set_seed(spec.seed);
  out->set_stability_margin(spec.stability_margin);
  if (spec.coarsest_step != 0.0) out->set_coarsest_step(spec.coarsest_step);
}

absl::StatusOr<BuiltMap> Build(const KindInputs& inputs, const storage::RecoverySpec& spec,
                               const BuildControl& control) {
  return BuildOrMerge(inputs, spec, control, nullptr);
}

namespace {

// A map as storage keeps it, refused (ResourceExhausted, with `advice`) over `max_bytes` in
// memory (0: no limit).
absl::StatusOr<BuiltMap> Stored(RecoveryMap map, const storage::RecoverySpec& spec,
                                std::size_t max_bytes, std::string_view advice) {
  if (max_bytes > 0 && map.memory_bytes() > max_bytes) {
    return absl::ResourceExhaustedError(
        fmt::format("the recovery map needs {} bytes in memory, over the {} byte limit; {}",
                    map.memory_bytes(), max_bytes, advice));
  }
  nlohmann::json stats = {
      {"num_vertices", map.num_vertices()}, {"num_edges", map.num_edges()},
      {"num_states", map.states().size()},  {"lattice_step", spec.lattice_step},
      {"build_limits", spec.build_limits},  {"stability_margin", spec.stability_margin}};
  // Only when adaptive: a regular map's stats are what they were.
  if (map.info().coarsest_step != 0.0) stats["coarsest_step"] = map.info().coarsest_step;
  std::string blob = map.Serialize();
  return BuiltMap{AnyMap(std::in_place_type<RecoveryMap>, std::move(map)), std::move(blob),
                  stats.dump()};
}

}  // namespace

absl::StatusOr<BuiltMap> BuildOrMerge(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                      const BuildControl& control,
                                      const std::vector<std::string>* parts) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  const robot::RobotModel& m = **model;
  const pim::RecoveryMapParams params = BuildParams(spec, m);
  const pim::RecoveryBuildOptions options = BuildOptions(control);
  absl::StatusOr<pim::RecoveryMap> map =
      parts == nullptr ? pim::RecoveryMap::Build(m, *inputs.surface, params, options)
                       : pim::RecoveryMap::MergeShards(m, *inputs.surface, params, *parts, options);
  if (!map.ok()) return map.status();
  return Stored(*std::move(map), spec, control.max_bytes,
                "use a larger lattice_step, or start footholdd with a larger --map-max-mb");
}

absl::StatusOr<BuiltMap> Grown(const RecoveryMap& map, const storage::RecoverySpec& spec,
                               std::size_t max_bytes) {
  return Stored(map, spec, max_bytes, "the map does not grow past --map-max-mb");
}

absl::StatusOr<std::string> BuildShard(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                       const BuildControl& control, int shard, int num_shards) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  return pim::RecoveryMap::BuildShard(**model, *inputs.surface, BuildParams(spec, **model), shard,
                                      num_shards, BuildOptions(control));
}

absl::StatusOr<RecoveryMap> Load(std::string_view blob, const storage::RecoverySpec& spec,
                                 const KindInputs& inputs) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  return pim::RecoveryMap::Deserialize(blob, **model, *inputs.surface);
}

void Export(const RecoveryMap& map, v1::RecoveryExport* out) {
  const pim::RecoveryMapInfo& info = map.info();
  const robot::RobotModel& model = map.model();
  out->set_robot(model.name());
  out->set_surface(map.surface().name());
  out->set_lattice_step(info.lattice_step);
  out->set_seed(info.seed);
  for (int j = 0; j < model.num_joints() && j < info.build_limits.size(); ++j) {
    (*out->mutable_build_limits())[model.joints()[j].name] = info.build_limits[j];
  }
  out->set_resolution(info.resolution);
  out->set_translation_invariant(info.translation_invariant);
  out->set_stability_margin(info.stability_margin);
  out->set_coarsest_step(info.coarsest_step);
  const pim::GroundCoverage coverage = map.coverage();
  for (std::size_t i = 0; i < coverage.positions.size(); ++i) {
    out->add_lattice_positions(coverage.positions[i]);
    out->add_contacts_at(coverage.contacts[i]);
  }
  out->set_num_vertices(map.num_vertices());
  out->set_num_edges(map.num_edges());
  const std::vector<std::string> names = model.contact_names();
  for (const pim::StateSummary& summary : map.states()) {
    v1::RecoveryStateSummary* state = out->add_states();
    state->set_state(pim::StateName(summary.state, names));
    state->set_vertices(summary.vertices);
    state->set_edges(summary.edges);
  }
}

void StatsToRecord(std::string_view stats_json, v1::MapRecord* out) {
  nlohmann::json j = nlohmann::json::parse(stats_json, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return;
  v1::RecoveryStats* s = out->mutable_recovery_stats();
  s->set_num_vertices(j.value("num_vertices", 0));
  s->set_num_edges(j.value("num_edges", 0));
  s->set_num_states(j.value("num_states", 0));
  s->set_lattice_step(j.value("lattice_step", 0.0));
  s->set_stability_margin(j.value("stability_margin", 0.0));
  s->set_coarsest_step(j.value("coarsest_step", 0.0));
  if (j.contains("build_limits") && j["build_limits"].is_object()) {
    for (const auto& [joint, limit] : j["build_limits"].items()) {
      if (limit.is_number()) (*s->mutable_build_limits())[joint] = limit.get<double>();
    }
  }
}

}  // namespace foothold::server::recovery_kind
