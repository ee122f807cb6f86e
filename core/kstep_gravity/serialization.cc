// Binary form, version 1: magic "FHKG", version, the parameters, the discretised points (to
// recognise the surface), the candidate bits (which (from, bin, to, branch) fly free: the
// expensive part of a build), FNV-1a checksum of everything before it. Trajectories, k and
// costs are recomputed on load from the bits by the build's own stages, so a loaded map is
// consistent by construction; a bit that names no launch is DataLoss.
#include <cstring>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/common/byte_io.h"
#include "core/kstep_gravity/map.h"
#include "core/kstep_gravity/map_data.h"

namespace foothold::kstep_gravity {
namespace {

constexpr char kMagic[4] = {'F', 'H', 'K', 'G'};
constexpr uint32_t kVersion = 1;

void WriteParams(ByteWriter& out, const MapParams& p) {
  out.F64(p.ds);
  out.U8(p.theta_max_rad ? 1 : 0);
  out.F64(p.theta_max_rad.value_or(0.0));
  out.F64(p.goal.center.x());
  out.F64(p.goal.center.y());
  out.F64(p.goal.radius);
  out.U32(static_cast<uint32_t>(p.speed_bins));
  out.F64(p.speed_min);
  out.F64(p.speed_max);
  out.F64(p.dv_max);
  out.F64(p.gravity.x());
  out.F64(p.gravity.y());
}

bool ReadParams(ByteReader& in, MapParams& p) {
  uint8_t has_theta = 0;
  double theta = 0.0, cx = 0.0, cy = 0.0, gx = 0.0, gy = 0.0;
  uint32_t bins = 0;
  if (!(in.F64(p.ds) && in.U8(has_theta) && in.F64(theta) && in.F64(cx) && in.F64(cy) &&
        in.F64(p.goal.radius) && in.U32(bins) && in.F64(p.speed_min) && in.F64(p.speed_max) &&
        in.F64(p.dv_max) && in.F64(gx) && in.F64(gy))) {
    return false;
  }
  if (has_theta > 1 || bins > 1024) return false;
  if (has_theta) p.theta_max_rad = theta;
  p.goal.center = Vec2(cx, cy);
  p.speed_bins = static_cast<int>(bins);
  p.gravity = Vec2(gx, gy);
  return true;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

std::string Map::Serialize() const {
  const internal::MapData& d = *data_;
  ByteWriter out;
  out.Raw(std::string_view(kMagic, 4));
  out.U32(kVersion);
  WriteParams(out, d.params);
  out.U32(static_cast<uint32_t>(d.points.size()));
  for (const geometry::SurfacePoint& p : d.points) {
    out.F64(p.position.x());
    out.F64(p.position.y());
  }
  out.U64(d.valid.size());
  for (uint64_t word : d.valid) out.U64(word);
  out.U64(Fnv1a64(out.bytes()));
  return out.Take();
}

absl::StatusOr<Map> Map::Deserialize(std::string_view bytes, const geometry::Surface& surface) {
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    return absl::InvalidArgumentError("not a kstep-gravity map (bad magic or too short)");
  }
  {
    ByteReader tail(bytes.substr(bytes.size() - 8));
    uint64_t stored = 0;
    tail.U64(stored);
    if (stored != Fnv1a64(bytes.substr(0, bytes.size() - 8))) {
      return absl::DataLossError("kstep-gravity map checksum mismatch (corrupt blob)");
    }
  }
  ByteReader in(bytes.substr(4, bytes.size() - 12));
  uint32_t version = 0;
  MapParams params;
  if (!in.U32(version)) return absl::DataLossError("kstep-gravity map truncated");
  if (version != kVersion) {
    return absl::InvalidArgumentError(
        absl::StrFormat("kstep-gravity map version %d, this build reads %d", version, kVersion));
  }
  if (!ReadParams(in, params)) return absl::DataLossError("kstep-gravity map: bad parameters");
  // The stored parameters pass the same checks as a build's (no memory bound: the blob exists).
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(surface, params, std::numeric_limits<std::size_t>::max());
  if (!data.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("kstep-gravity map: ", data.status().message()));
  }
  internal::MapData& d = **data;
  uint32_t n = 0;
  if (!in.U32(n) || n != d.points.size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "kstep-gravity map has %d points, this surface gives %d at ds=%g: another surface", n,
        d.points.size(), params.ds));
  }
  for (const geometry::SurfacePoint& p : d.points) {
    double x = 0.0, y = 0.0;
    if (!in.F64(x) || !in.F64(y)) return absl::DataLossError("kstep-gravity map truncated");
    if (!SameBits(x, p.position.x()) || !SameBits(y, p.position.y())) {
      return absl::InvalidArgumentError(
          "kstep-gravity map's points differ from this surface's: built on another surface");
    }
  }
  uint64_t words = 0;
  const uint64_t expected = static_cast<uint64_t>((d.num_candidates() + 63) / 64);
  if (!in.U64(words) || words != expected || in.remaining() != 8 * words) {
    return absl::DataLossError("kstep-gravity map: candidate bits have the wrong length");
  }
  d.valid.resize(static_cast<size_t>(words));
  for (uint64_t& word : d.valid) in.U64(word);
  const int64_t used = d.num_candidates() % 64;
  if (used != 0 && (d.valid.back() >> used) != 0) {
    return absl::DataLossError("kstep-gravity map: padding bits set");
  }
  if (absl::Status s = internal::MakeTrajectories(d); !s.ok()) return s;
  if (absl::Status s = internal::AssignKSteps(d, [](double) { return absl::OkStatus(); });
      !s.ok()) {
    return s;
  }
  d.memory_bytes = d.trajectories.size() * (sizeof(Trajectory) + 3 * sizeof(double)) +
                   d.valid.size() * sizeof(uint64_t) + d.departures.memory_bytes();
  return Map(std::shared_ptr<const internal::MapData>(*std::move(data)));
}

}  // namespace foothold::kstep_gravity
