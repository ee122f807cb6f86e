// Map::Serialize and Map::Deserialize.
//
// Format (little-endian), version 1:
//   magic "FHKSTEP\0" | u32 version | f64 ds | u8 has_theta | f64 theta | f64 goal x, y, r
//   | u32 loops | u64 points per loop ... | u32 N | N x (f64 x, f64 y)
//   | u64 free pairs | u64 words | words x u64 (the FreePairs triangle) | u64 FNV-1a of all before
//
// Only the expensive part is stored: which pairs of points see each other (N(N-1)/2 bits,
// 39 KB at ds = 0.05 in the thesis room). k-step numbers and costs are a pure function of it
// and are recomputed on load in milliseconds, so a loaded map is consistent by construction.
// Points are derived from the surface and ds again; the stored copy only proves that the
// surface is the one the map was built on.
#include <cmath>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/common/byte_io.h"
#include "core/kstep/map.h"
#include "core/kstep/map_data.h"

namespace foothold::kstep {
namespace {

constexpr std::string_view kMagic("FHKSTEP\0", 8);
constexpr uint32_t kVersion = 1;
// Stored and recomputed points must agree to rounding; anything more is another surface.
constexpr double kPointTolerance = 1e-9;

absl::Status Truncated(const ByteReader& reader, const char* field) {
  return absl::DataLossError(absl::StrFormat(
      "k-step map bytes are truncated: ran out at byte %d reading %s", reader.position(), field));
}

}  // namespace

std::string Map::Serialize() const {
  const internal::MapData& data = *data_;
  ByteWriter out;
  out.Raw(kMagic);
  out.U32(kVersion);
  out.F64(data.params.ds);
  out.U8(data.params.theta_max_rad ? 1 : 0);
  out.F64(data.params.theta_max_rad.value_or(0.0));
  out.F64(data.params.goal.center.x());
  out.F64(data.params.goal.center.y());
  out.F64(data.params.goal.radius);
  out.U32(static_cast<uint32_t>(data.loop_counts.size()));
  for (int64_t count : data.loop_counts) out.U64(static_cast<uint64_t>(count));
  out.U32(static_cast<uint32_t>(data.points.size()));
  for (const geometry::SurfacePoint& point : data.points) {
    out.F64(point.position.x());
    out.F64(point.position.y());
  }
  const FreePairs& pairs = data.pairs;
  out.U64(static_cast<uint64_t>(pairs.num_free_pairs()));
  out.U64(pairs.words().size());
  for (uint64_t word : pairs.words()) out.U64(word);
  out.U64(Fnv1a64(out.bytes()));
  return out.Take();
}

namespace {

// The magic, the length and the checksum: the bytes are whole and ours.
absl::Status CheckEnvelope(std::string_view bytes) {
  if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic) {
    return absl::InvalidArgumentError("not a k-step map: the bytes do not start with FHKSTEP");
  }
  if (bytes.size() < kMagic.size() + 4 + 8) return absl::DataLossError("k-step map is truncated");
  ByteReader tail(bytes.substr(bytes.size() - 8));
  uint64_t stored = 0;
  tail.U64(stored);
  if (stored != Fnv1a64(bytes.substr(0, bytes.size() - 8))) {
    return absl::DataLossError("k-step map bytes are corrupt: checksum mismatch");
  }
  return absl::OkStatus();
}

// The format version and the map's parameters (ds, theta, goal).
absl::StatusOr<MapParams> ReadParams(ByteReader& in) {
  std::string_view magic;
  in.Raw(kMagic.size(), magic);
  uint32_t version = 0;
  if (!in.U32(version)) return Truncated(in, "version");
  if (version != kVersion) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "k-step map format version %d is not supported (this build reads %d)", version, kVersion));
  }
  MapParams params;
  uint8_t has_theta = 0;
  double theta = 0.0, gx = 0.0, gy = 0.0;
  if (!in.F64(params.ds)) return Truncated(in, "ds");
  if (!in.U8(has_theta) || !in.F64(theta)) return Truncated(in, "theta_max_rad");
  if (has_theta > 1) return absl::DataLossError("k-step map has a corrupt theta flag");
  if (has_theta) params.theta_max_rad = theta;
  if (!in.F64(gx) || !in.F64(gy) || !in.F64(params.goal.radius)) return Truncated(in, "goal");
  params.goal.center = Vec2(gx, gy);
  return params;
}

// The stored discretisation is the one `prepared` made of this surface: loops, counts, points.
absl::Status CheckSameSurface(ByteReader& in, const internal::MapData& prepared) {
  uint32_t num_loops = 0;
  if (!in.U32(num_loops)) return Truncated(in, "loop count");
  if (num_loops != prepared.loop_counts.size()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("k-step map was built on another surface: it has %d loops, this surface %d",
                        num_loops, prepared.loop_counts.size()));
  }
  for (uint32_t loop = 0; loop < num_loops; ++loop) {
    uint64_t count = 0;
    if (!in.U64(count)) return Truncated(in, "points per loop");
    if (count != static_cast<uint64_t>(prepared.loop_counts[loop])) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "k-step map was built on another surface: loop %d has %d points in the map, %d here",
          loop, count, prepared.loop_counts[loop]));
    }
  }
  uint32_t num_points = 0;
  if (!in.U32(num_points)) return Truncated(in, "point count");
  if (num_points != prepared.points.size()) {
    return absl::DataLossError("k-step map point count disagrees with its loop counts");
  }
  for (uint32_t i = 0; i < num_points; ++i) {
    double x = 0.0, y = 0.0;
    if (!in.F64(x) || !in.F64(y)) return Truncated(in, "points");
    const Vec2& here = prepared.points[i].position;
    if (!(std::abs(x - here.x()) <= kPointTolerance * (1.0 + std::abs(here.x()))) ||
        !(std::abs(y - here.y()) <= kPointTolerance * (1.0 + std::abs(here.y())))) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "k-step map was built on another surface: point %d is (%g, %g) in the map, (%g, %g) "
          "here",
          i, x, y, here.x(), here.y()));
    }
  }
  return absl::OkStatus();
}

// The trajectory set T: its bit words, which must fill the rest of the bytes exactly.
absl::StatusOr<FreePairs> ReadTrajectorySet(ByteReader& in, int num_points) {
  uint64_t num_free = 0, num_words = 0;
  if (!in.U64(num_free) || !in.U64(num_words)) return Truncated(in, "trajectory set size");
  FreePairs pairs(num_points);
  if (num_words != pairs.words().size()) {
    return absl::DataLossError(
        absl::StrFormat("k-step map trajectory set has %d words, %d points need %d", num_words,
                        num_points, pairs.words().size()));
  }
  for (uint64_t& word : pairs.mutable_words()) {
    if (!in.U64(word)) return Truncated(in, "trajectory set");
  }
  if (in.remaining() != 0) {
    return absl::DataLossError(
        absl::StrFormat("k-step map has %d unexpected trailing bytes", in.remaining()));
  }
  if (!pairs.PaddingIsClear() || static_cast<uint64_t>(pairs.num_free_pairs()) != num_free) {
    return absl::DataLossError("k-step map trajectory set is corrupt");
  }
  return pairs;
}

}  // namespace

absl::StatusOr<Map> Map::Deserialize(std::string_view bytes, const geometry::Surface& surface,
                                     int threads) {
  if (absl::Status whole = CheckEnvelope(bytes); !whole.ok()) return whole;
  ByteReader in(bytes.substr(0, bytes.size() - 8));
  absl::StatusOr<MapParams> params = ReadParams(in);
  if (!params.ok()) return params.status();
  // Validates ds, theta and the goal against this surface, and rediscretises it.
  absl::StatusOr<std::unique_ptr<internal::MapData>> data =
      internal::PrepareMapData(surface, *params, BuildOptions{}.max_bytes);
  if (!data.ok()) return data.status();
  if (absl::Status same = CheckSameSurface(in, **data); !same.ok()) return same;
  absl::StatusOr<FreePairs> pairs = ReadTrajectorySet(in, static_cast<int>((*data)->points.size()));
  if (!pairs.ok()) return pairs.status();

  BuildOptions no_options;
  BuildProgress progress(no_options);
  WorkerTeam team(WorkerTeam::ThreadsFor(threads, static_cast<int64_t>(pairs->num_free_pairs())));
  if (absl::Status status =
          internal::CompleteMapData(**data, *std::move(pairs), team, progress, 0.0, 1.0);
      !status.ok()) {
    return status;
  }
  return Map(std::shared_ptr<const internal::MapData>(*std::move(data)));
}

}  // namespace foothold::kstep
