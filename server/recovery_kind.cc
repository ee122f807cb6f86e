#include "server/recovery_kind.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/pim/build_check.h"
#include "core/pim/build_estimate.h"
#include "core/pim/builder.h"
#include "core/pim/roadmap_check.h"
#include "core/statics/margin.h"
#include "server/fmt_absl.h"
#include "server/validate.h"

namespace foothold::server::recovery_kind {
namespace {

// The core's build parameters for a spec (shared by the size check and the build).
pim::RecoveryBuildParams BuildParams(const storage::RecoverySpec& spec,
                                     const robot::RobotModel& m) {
  pim::RecoveryBuildParams params;
  params.sampling.step = spec.lattice_step;
  params.seed = spec.seed;
  params.stability_margin = spec.stability_margin;
  params.build_limits = m.torque_limits();
  for (int j = 0; j < m.num_joints(); ++j) {
    auto it = spec.build_limits.find(m.joints()[j].name);
    if (it != spec.build_limits.end()) params.build_limits[j] = it->second;
  }
  return params;
}

int NumStates(const pim::Roadmap& map, int num_contacts) {
  int n = 0;
  for (pim::ContactState s = 0; s < (pim::ContactState{1} << num_contacts); ++s) {
    if (!map.VerticesIn(s).empty()) ++n;
  }
  return n;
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
  // The rest of what BuildRoadmap would refuse (the limits' spread), before any record exists.
  if (absl::Status check = pim::CheckBuildParams(**model, surface, BuildParams(spec, **model));
      !check.ok()) {
    return absl::InvalidArgumentError(fmt::format("spec.recovery: {}", check.message()));
  }
  // Before any record exists: a too-fine step or too large a robot is refused with the size
  // and time it could reach.
  if (absl::Status size = pim::CheckBuildSize(**model, surface, BuildParams(spec, **model),
                                              limits.max_bytes, limits.max_build_seconds);
      !size.ok()) {
    const bool slow = size.message().find("minute limit") != absl::string_view::npos;
    return absl::Status(size.code(),
                        fmt::format("spec.recovery.lattice_step: {}, or start footholdd with a "
                                    "larger {}",
                                    size.message(), slow ? "--map-max-minutes" : "--map-max-mb"));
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
}

absl::StatusOr<BuiltMap> Build(const KindInputs& inputs, const storage::RecoverySpec& spec,
                               const BuildControl& control) {
  return BuildOrMerge(inputs, spec, control, nullptr);
}

absl::StatusOr<BuiltMap> BuildOrMerge(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                      const BuildControl& control,
                                      const std::vector<std::string>* parts) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  const robot::RobotModel& m = **model;
  const pim::RecoveryBuildParams params = BuildParams(spec, m);
  pim::RecoveryBuildOptions options;
  if (control.progress) {
    options.progress = [&control](double f, const std::string&) { control.progress(f); };
  }
  options.stop = control.stop;
  absl::StatusOr<pim::Roadmap> roadmap =
      parts == nullptr ? pim::BuildRoadmap(m, *inputs.surface, params, options)
                       : pim::MergeShards(m, *inputs.surface, params, *parts, options);
  if (!roadmap.ok()) return roadmap.status();
  if (control.max_bytes > 0 && roadmap->memory_bytes() > control.max_bytes) {
    return absl::ResourceExhaustedError(fmt::format(
        "the recovery map needs {} bytes in memory, over the {} byte limit; use a larger "
        "lattice_step, or start footholdd with a larger --map-max-mb",
        roadmap->memory_bytes(), control.max_bytes));
  }
  nlohmann::json stats = {{"num_vertices", roadmap->vertices().size()},
                          {"num_edges", roadmap->edges().size()},
                          {"num_states", NumStates(*roadmap, m.num_contacts())},
                          {"lattice_step", spec.lattice_step},
                          {"build_limits", spec.build_limits},
                          {"stability_margin", spec.stability_margin}};
  std::string blob = roadmap->Serialize();
  RecoveryMap map{*std::move(roadmap), *model, inputs.surface};
  return BuiltMap{AnyMap(std::in_place_type<RecoveryMap>, std::move(map)), std::move(blob),
                  stats.dump()};
}

absl::StatusOr<std::string> BuildShard(const KindInputs& inputs, const storage::RecoverySpec& spec,
                                       const BuildControl& control, int shard, int num_shards) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  pim::RecoveryBuildOptions options;
  if (control.progress) {
    options.progress = [&control](double f, const std::string&) { control.progress(f); };
  }
  options.stop = control.stop;
  return pim::BuildShard(**model, *inputs.surface, BuildParams(spec, **model), shard, num_shards,
                         options);
}

absl::StatusOr<RecoveryMap> Load(std::string_view blob, const storage::RecoverySpec& spec,
                                 const KindInputs& inputs) {
  absl::StatusOr<std::shared_ptr<const robot::RobotModel>> model = inputs.robot(spec.robot);
  if (!model.ok()) return model.status();
  absl::StatusOr<pim::Roadmap> roadmap = pim::Roadmap::Deserialize(blob);
  if (!roadmap.ok()) return roadmap.status();
  if (absl::Status fits = pim::CheckRoadmapFits(*roadmap, **model); !fits.ok()) return fits;
  return RecoveryMap{*std::move(roadmap), *model, inputs.surface};
}

void Export(const RecoveryMap& map, v1::RecoveryExport* out) {
  const pim::RoadmapInfo& info = map.roadmap.info();
  const robot::RobotModel& model = *map.model;
  out->set_robot(model.name());
  out->set_surface(map.surface->name());
  out->set_lattice_step(info.lattice_step);
  out->set_seed(info.seed);
  for (int j = 0; j < model.num_joints() && j < info.build_limits.size(); ++j) {
    (*out->mutable_build_limits())[model.joints()[j].name] = info.build_limits[j];
  }
  out->set_resolution(info.resolution);
  out->set_translation_invariant(info.translation_invariant);
  out->set_stability_margin(info.stability_margin);
  out->set_num_vertices(static_cast<int>(map.roadmap.vertices().size()));
  out->set_num_edges(static_cast<int>(map.roadmap.edges().size()));
  std::vector<std::string> names;
  for (const robot::ContactPoint& c : model.contacts()) names.push_back(c.name);
  for (pim::ContactState s = 0; s < (pim::ContactState{1} << model.num_contacts()); ++s) {
    const std::vector<int>& vertices = map.roadmap.VerticesIn(s);
    if (vertices.empty()) continue;
    int edges = 0;
    for (int v : vertices) {
      const auto [begin, end] = map.roadmap.OutEdges(v);
      edges += end - begin;
    }
    v1::RecoveryStateSummary* state = out->add_states();
    state->set_state(pim::StateName(s, names));
    state->set_vertices(static_cast<int>(vertices.size()));
    state->set_edges(edges);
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
  if (j.contains("build_limits") && j["build_limits"].is_object()) {
    for (const auto& [joint, limit] : j["build_limits"].items()) {
      if (limit.is_number()) (*s->mutable_build_limits())[joint] = limit.get<double>();
    }
  }
}

}  // namespace foothold::server::recovery_kind
