// What a map is built from, as storage keeps it: one struct per map kind in a variant, a
// canonical JSON form (stored, and part of the build key), and the kind's name. Adding a map
// kind means adding a struct here and its two JSON cases.
#ifndef FOOTHOLD_STORAGE_MAP_SPEC_H_
#define FOOTHOLD_STORAGE_MAP_SPEC_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "absl/status/statusor.h"

namespace foothold::storage {

struct KStepSpec {
  double ds = 0.25;
  std::optional<double> theta_max_deg;  // unset: each loop's own limit
  double goal_x = 0.0;
  double goal_y = 0.0;
  double goal_radius = 0.0;

  bool operator==(const KStepSpec&) const = default;
};

// A recovery map (core/pim). The robot enters the build key by content hash, not by name.
struct RecoverySpec {
  std::string robot;
  double lattice_step = 0.3;
  std::map<std::string, double> build_limits;  // per joint name, Nm (resolved: every joint)
  std::uint64_t seed = 1;
  // m. Records stored before margins existed have none: their maps were built at 0.
  double stability_margin = 0.02;
  // m: 0, a regular lattice; otherwise an adaptive one widening up to this. Stored only when
  // set, so a regular map's record is what it was before adaptive lattices existed.
  double coarsest_step = 0.0;

  bool operator==(const RecoverySpec&) const = default;
};

// A K-step map under gravity (core/kstep_gravity).
struct KStepGravitySpec {
  double ds = 0.25;
  std::optional<double> theta_max_deg;
  double goal_x = 0.0;
  double goal_y = 0.0;
  double goal_radius = 0.0;
  int speed_bins = 1;
  double speed_min = 1.0;
  double speed_max = 1.0;
  double dv_max = 0.0;
  double gravity_x = 0.0;
  double gravity_y = -9.81;

  bool operator==(const KStepGravitySpec&) const = default;
};

using MapSpec = std::variant<KStepSpec, RecoverySpec, KStepGravitySpec>;

// The registered robot a spec is built from, if its kind has one ("" otherwise).
std::string RobotOf(const MapSpec& spec);

// "kstep", ...: the `kind` column and the CLI's --kind.
std::string_view KindName(const MapSpec& spec);

// Canonical JSON of the parameters (fixed key order, shortest round-trip numbers).
std::string SpecToJson(const MapSpec& spec);
absl::StatusOr<MapSpec> SpecFromJson(std::string_view kind, std::string_view json);

// The build key: equal keys mean the same map. Surface and robot enter by content hash, so
// renaming an input does not change the key and changed content does.
std::string BuildKey(const MapSpec& spec, std::string_view surface_hash,
                     std::string_view robot_hash = "");

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_MAP_SPEC_H_
