#include "server/map_kinds.h"

#include "server/kstep_kind.h"

namespace foothold::server {

absl::StatusOr<storage::MapSpec> SpecFromProto(const v1::MapSpec& spec,
                                               const geometry::Surface& surface,
                                               std::size_t max_bytes) {
  switch (spec.kind_case()) {
    case v1::MapSpec::kKstep: {
      absl::StatusOr<storage::KStepSpec> s = kstep_kind::SpecFromProto(spec.kstep(), surface, max_bytes);
      if (!s.ok()) return s.status();
      return storage::MapSpec(*s);
    }
    case v1::MapSpec::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError("spec must set a map kind (spec.kstep)");
}

void SpecToProto(const storage::MapSpec& spec, v1::MapSpec* out) {
  if (const auto* k = std::get_if<storage::KStepSpec>(&spec)) {
    kstep_kind::SpecToProto(*k, out->mutable_kstep());
  }
}

absl::StatusOr<BuiltMap> BuildMap(const geometry::Surface& surface, const storage::MapSpec& spec,
                                  const BuildControl& control) {
  return std::visit(
      [&](const storage::KStepSpec& s) { return kstep_kind::Build(surface, s, control); }, spec);
}

absl::StatusOr<AnyMap> LoadMap(const storage::MapSpec& spec, std::string_view blob,
                               const geometry::Surface& surface) {
  return std::visit(
      [&](const storage::KStepSpec&) -> absl::StatusOr<AnyMap> {
        absl::StatusOr<kstep::Map> map = kstep_kind::Load(blob, surface);
        if (!map.ok()) return map.status();
        return AnyMap(std::in_place_type<kstep::Map>, *std::move(map));
      },
      spec);
}

std::size_t MemoryBytes(const AnyMap& map) {
  return std::visit([](const auto& m) { return m.memory_bytes(); }, map);
}

absl::StatusOr<v1::PlanResponse> Plan(const AnyMap& map, const v1::PlanRequest& request) {
  return std::visit([&](const kstep::Map& m) { return kstep_kind::Plan(m, request); }, map);
}

void Export(const AnyMap& map, v1::ExportMapResponse* out) {
  std::visit([&](const kstep::Map& m) { kstep_kind::Export(m, out->mutable_kstep()); }, map);
}

void StatsToRecord(const storage::MapSpec& spec, std::string_view stats_json, v1::MapRecord* out) {
  std::visit([&](const storage::KStepSpec&) { kstep_kind::StatsToRecord(stats_json, out); }, spec);
}

}  // namespace foothold::server
