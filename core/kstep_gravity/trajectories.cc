// The trajectory set: which (from, bin, to, branch) launches fly free, and what they are.
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "core/geometry/free_segment_tester.h"
#include "core/kstep_gravity/ballistic.h"
#include "core/kstep_gravity/flight.h"
#include "core/kstep_gravity/map_data.h"

namespace foothold::kstep_gravity::internal {
namespace {

void SetBit(std::vector<uint64_t>& bits, int64_t index) {
  bits[static_cast<size_t>(index / 64)] |= uint64_t{1} << (index % 64);
}
bool GetBit(const std::vector<uint64_t>& bits, int64_t index) {
  return (bits[static_cast<size_t>(index / 64)] >> (index % 64)) & 1;
}

// Without gravity the flight is the straight segment and its freedom that of the first kind
// (the same tester, asked about the pair in the same order), the same for every speed.
void FreeStraightFlights(MapData& data, const StopCheck& check, absl::Status& status) {
  const int n = static_cast<int>(data.points.size());
  const geometry::FreeSegmentTester tester(data.surface);
  for (int i = 0; i < n && status.ok(); ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!tester.Free(data.points[i].position, data.points[j].position)) continue;
      for (int b = 0; b < data.num_bins(); ++b) {
        SetBit(data.valid, data.CandidateIndex(i, b, j, 0));
        SetBit(data.valid, data.CandidateIndex(j, b, i, 0));
      }
    }
    status = check(0.8 * (i + 1) / n);
  }
}

void FreeBallisticFlights(MapData& data, const StopCheck& check, absl::Status& status) {
  const int n = static_cast<int>(data.points.size());
  const Vec2& g = data.params.gravity;
  for (int i = 0; i < n && status.ok(); ++i) {
    const Vec2& from = data.points[i].position;
    for (int b = 0; b < data.num_bins(); ++b) {
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const Launches launches = LaunchesThrough(from, data.points[j].position, data.speeds[b], g);
        for (size_t h = 0; h < static_cast<size_t>(launches.size); ++h) {
          // Leaving into free space is part of being free (a launch into the wall touches it).
          if (launches.launch[h].velocity.dot(data.points[i].normal) <= 0.0) continue;
          if (FlightInFreeSpace(data.surface, from, launches.launch[h].velocity, g,
                                launches.launch[h].time)) {
            SetBit(data.valid, data.CandidateIndex(i, b, j, static_cast<int>(h)));
          }
        }
      }
    }
    status = check(0.8 * (i + 1) / n);
  }
}

}  // namespace

absl::Status FindFreeFlights(MapData& data, const StopCheck& check) {
  data.valid.assign(static_cast<size_t>((data.num_candidates() + 63) / 64), 0);
  absl::Status status;
  if (data.zero_gravity()) {
    FreeStraightFlights(data, check, status);
  } else {
    FreeBallisticFlights(data, check, status);
  }
  return status;
}

absl::Status MakeTrajectories(MapData& data) {
  const int n = static_cast<int>(data.points.size());
  const Vec2& g = data.params.gravity;
  data.trajectories.clear();
  data.launch_angle.clear();
  data.arrival_angle.clear();
  data.arrival_speed.clear();
  for (int i = 0; i < n; ++i) {
    for (int b = 0; b < data.num_bins(); ++b) {
      const double v = data.speeds[b];
      for (int j = 0; j < n; ++j) {
        const int64_t first = data.CandidateIndex(i, b, j, 0);
        bool any = false;
        for (int h = 0; h < data.branches; ++h) any = any || GetBit(data.valid, first + h);
        if (!any) continue;
        if (j == i) return absl::DataLossError("map names a flight from a point to itself");
        const Vec2 d = data.points[j].position - data.points[i].position;
        const Launches launches =
            LaunchesThrough(data.points[i].position, data.points[j].position, v, g);
        for (int h = 0; h < data.branches; ++h) {
          if (!GetBit(data.valid, first + h)) continue;
          if (h >= static_cast<int>(static_cast<size_t>(launches.size))) {
            return absl::DataLossError(absl::StrFormat(
                "map names launch %d from point %d to %d at speed %g, which does not exist", h, i,
                j, v));
          }
          Trajectory t;
          t.from = i;
          t.to = j;
          t.speed_bin = static_cast<uint8_t>(b);
          t.branch = static_cast<Branch>(h);
          t.launch_velocity = launches.launch[h].velocity;
          t.flight_time = launches.launch[h].time;
          t.arrival_velocity = VelocityAt(t.launch_velocity, g, t.flight_time);
          data.trajectories.push_back(t);
          // Straight flights take the first kind's angle (of the chord, bit for bit).
          const double launch = data.zero_gravity() ? kstep::DirectionAngle(d)
                                                    : kstep::DirectionAngle(t.launch_velocity);
          data.launch_angle.push_back(launch);
          data.arrival_angle.push_back(
              data.zero_gravity() ? launch : kstep::DirectionAngle(t.arrival_velocity));
          // Energy: v^2 + 2 g.d, exact for g = 0.
          data.arrival_speed.push_back(std::sqrt(std::max(0.0, v * v + 2.0 * g.dot(d))));
        }
      }
    }
  }
  if (data.trajectories.size() > static_cast<size_t>(INT32_MAX)) {
    return absl::ResourceExhaustedError("more trajectories than 32-bit ids can number");
  }
  return absl::OkStatus();
}

}  // namespace foothold::kstep_gravity::internal
