#include "server/map_kinds.h"

#include "server/kstep_gravity_kind.h"
#include "server/kstep_kind.h"
#include "server/recovery_kind.h"

namespace foothold::server {

absl::StatusOr<storage::MapSpec> SpecFromProto(const v1::MapSpec& spec, const KindInputs& inputs,
                                               const MapLimits& limits) {
  switch (spec.kind_case()) {
    case v1::MapSpec::kKstep: {
      absl::StatusOr<storage::KStepSpec> s =
          kstep_kind::SpecFromProto(spec.kstep(), *inputs.surface, limits.max_bytes);
      if (!s.ok()) return s.status();
      return storage::MapSpec(*s);
    }
    case v1::MapSpec::kRecovery: {
      absl::StatusOr<storage::RecoverySpec> s =
          recovery_kind::SpecFromProto(spec.recovery(), inputs, limits);
      if (!s.ok()) return s.status();
      return storage::MapSpec(*s);
    }
    case v1::MapSpec::kKstepGravity: {
      absl::StatusOr<storage::KStepGravitySpec> s = kstep_gravity_kind::SpecFromProto(
          spec.kstep_gravity(), *inputs.surface, limits.max_bytes);
      if (!s.ok()) return s.status();
      return storage::MapSpec(*s);
    }
    case v1::MapSpec::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError(
      "spec must set a map kind (spec.kstep, spec.kstep_gravity or spec.recovery)");
}

void SpecToProto(const storage::MapSpec& spec, v1::MapSpec* out) {
  if (const auto* k = std::get_if<storage::KStepSpec>(&spec)) {
    kstep_kind::SpecToProto(*k, out->mutable_kstep());
  } else if (const auto* r = std::get_if<storage::RecoverySpec>(&spec)) {
    recovery_kind::SpecToProto(*r, out->mutable_recovery());
  } else if (const auto* g = std::get_if<storage::KStepGravitySpec>(&spec)) {
    kstep_gravity_kind::SpecToProto(*g, out->mutable_kstep_gravity());
  }
}

absl::StatusOr<BuiltMap> BuildMap(const KindInputs& inputs, const storage::MapSpec& spec,
                                  const BuildControl& control) {
  struct Visitor {
    const KindInputs& inputs;
    const BuildControl& control;
    absl::StatusOr<BuiltMap> operator()(const storage::KStepSpec& s) const {
      return kstep_kind::Build(*inputs.surface, s, control);
    }
    absl::StatusOr<BuiltMap> operator()(const storage::RecoverySpec& s) const {
      return recovery_kind::Build(inputs, s, control);
    }
    absl::StatusOr<BuiltMap> operator()(const storage::KStepGravitySpec& s) const {
      return kstep_gravity_kind::Build(*inputs.surface, s, control);
    }
  };
  return std::visit(Visitor{inputs, control}, spec);
}

absl::StatusOr<AnyMap> LoadMap(const storage::MapSpec& spec, std::string_view blob,
                               const KindInputs& inputs) {
  struct Visitor {
    std::string_view blob;
    const KindInputs& inputs;
    absl::StatusOr<AnyMap> operator()(const storage::KStepSpec&) const {
      absl::StatusOr<kstep::Map> map = kstep_kind::Load(blob, *inputs.surface);
      if (!map.ok()) return map.status();
      return AnyMap(std::in_place_type<kstep::Map>, *std::move(map));
    }
    absl::StatusOr<AnyMap> operator()(const storage::RecoverySpec& s) const {
      absl::StatusOr<RecoveryMap> map = recovery_kind::Load(blob, s, inputs);
      if (!map.ok()) return map.status();
      return AnyMap(std::in_place_type<RecoveryMap>, *std::move(map));
    }
    absl::StatusOr<AnyMap> operator()(const storage::KStepGravitySpec&) const {
      absl::StatusOr<kstep_gravity::Map> map = kstep_gravity_kind::Load(blob, *inputs.surface);
      if (!map.ok()) return map.status();
      return AnyMap(std::in_place_type<kstep_gravity::Map>, *std::move(map));
    }
  };
  return std::visit(Visitor{blob, inputs}, spec);
}

std::size_t MemoryBytes(const AnyMap& map) {
  return std::visit([](const auto& m) { return m.memory_bytes(); }, map);
}

absl::StatusOr<v1::PlanResponse> Plan(const AnyMap& map, const v1::PlanRequest& request,
                                      const Termination& stop, const GrowHook& grow) {
  if (stop.ShouldStop()) return stop.Status("plan");
  struct Visitor {
    const v1::PlanRequest& request;
    const Termination& stop;
    const GrowHook& grow;
    absl::StatusOr<v1::PlanResponse> operator()(const kstep::Map& m) const {
      return kstep_kind::Plan(m, request);
    }
    absl::StatusOr<v1::PlanResponse> operator()(const RecoveryMap& m) const {
      return recovery_kind::Plan(m, request, stop, grow);
    }
    absl::StatusOr<v1::PlanResponse> operator()(const kstep_gravity::Map& m) const {
      return kstep_gravity_kind::Plan(m, request);
    }
  };
  return std::visit(Visitor{request, stop, grow}, map);
}

void Export(const AnyMap& map, v1::ExportMapResponse* out) {
  if (const auto* k = std::get_if<kstep::Map>(&map)) {
    kstep_kind::Export(*k, out->mutable_kstep());
  } else if (const auto* r = std::get_if<RecoveryMap>(&map)) {
    recovery_kind::Export(*r, out->mutable_recovery());
  } else if (const auto* g = std::get_if<kstep_gravity::Map>(&map)) {
    kstep_gravity_kind::Export(*g, out->mutable_kstep_gravity());
  }
}

void StatsToRecord(const storage::MapSpec& spec, std::string_view stats_json, v1::MapRecord* out) {
  if (std::holds_alternative<storage::KStepSpec>(spec)) {
    kstep_kind::StatsToRecord(stats_json, out);
  } else if (std::holds_alternative<storage::KStepGravitySpec>(spec)) {
    kstep_gravity_kind::StatsToRecord(stats_json, out);
  } else {
    recovery_kind::StatsToRecord(stats_json, out);
  }
}

}  // namespace foothold::server
