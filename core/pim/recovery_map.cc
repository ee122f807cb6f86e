#include "core/pim/recovery_map.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/pim/internal/answer.h"
#include "core/pim/internal/build_check.h"
#include "core/pim/internal/build_estimate.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/grower.h"
#include "core/pim/internal/model_fingerprint.h"
#include "core/pim/internal/pose_check.h"
#include "core/pim/internal/recovery_map_data.h"
#include "core/pim/internal/roadmap_check.h"
#include "core/pim/internal/sampling.h"
#include "text/quote.h"

namespace foothold::pim {
namespace {

// The model and the ground copied next to the graph: a few kB for any robot kMaxJoints allows
// and any profile a service accepts (the server counted 4096 bytes before the facade).
constexpr std::size_t kCopiesBytes = 4096;

// The builder's full parameters for the facade's: the finer settings keep their defaults.
RecoveryBuildParams BuilderParams(const RecoveryMapParams& params) {
  RecoveryBuildParams out;
  out.sampling.step = params.lattice_step;
  out.sampling.coarsest_step = params.coarsest_step;
  out.build_limits = params.build_limits;
  out.stability_margin = params.stability_margin;
  out.seed = params.seed;
  out.threads = params.threads;
  return out;
}

absl::StatusOr<RecoveryMap> Wrapped(absl::StatusOr<Roadmap> roadmap, const robot::RobotModel& model,
                                    const geometry::Surface& surface) {
  if (!roadmap.ok()) return roadmap.status();
  return internal::RecoveryMapData::Wrap(*std::move(roadmap), model, surface);
}

// That bytes which passed their own checks were made for `model`: its name in every format,
// its fingerprint from format 3 on.
absl::Status CheckBuiltFor(const Roadmap& roadmap, const robot::RobotModel& model) {
  const RecoveryMapInfo& info = roadmap.info();
  if (info.robot != model.name()) {
    // The stored name is whatever the bytes say: quoted, as any text from outside.
    return absl::FailedPreconditionError(
        absl::StrFormat("the recovery map was built for robot %s, not for robot %s",
                        QuoteText(info.robot), QuoteText(model.name())));
  }
  const std::uint64_t given = ModelFingerprint(model);
  if (info.model_fingerprint != 0 && info.model_fingerprint != given) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "the recovery map was built for another model of robot %s (fingerprint %016x, the "
        "robot given has %016x): its links, joints, contacts or limits have changed since; "
        "build the map again",
        QuoteText(model.name()), info.model_fingerprint, given));
  }
  return CheckRoadmapFits(roadmap, model);
}

}  // namespace

namespace internal {

RecoveryMap RecoveryMapData::Wrap(Roadmap roadmap, const robot::RobotModel& model,
                                  const geometry::Surface& surface) {
  roadmap.set_model_fingerprint(ModelFingerprint(model));
  return RecoveryMap(
      std::make_shared<const RecoveryMapData>(RecoveryMapData{std::move(roadmap), model, surface}));
}

}  // namespace internal

RecoveryMap::RecoveryMap(std::shared_ptr<const internal::RecoveryMapData> data)
    : data_(std::move(data)) {}

absl::StatusOr<RecoveryMap> RecoveryMap::Build(const robot::RobotModel& model,
                                               const geometry::Surface& surface,
                                               const RecoveryMapParams& params,
                                               const RecoveryBuildOptions& options) {
  return Wrapped(BuildRoadmap(model, surface, BuilderParams(params), options), model, surface);
}

absl::Status RecoveryMap::Check(const robot::RobotModel& model, const geometry::Surface& surface,
                                const RecoveryMapParams& params, std::size_t max_bytes,
                                double max_build_seconds) {
  const RecoveryBuildParams builder = BuilderParams(params);
  if (absl::Status check = CheckBuildParams(model, surface, builder); !check.ok()) return check;
  return CheckBuildSize(model, surface, builder, max_bytes, max_build_seconds);
}

absl::StatusOr<std::string> RecoveryMap::BuildShard(const robot::RobotModel& model,
                                                    const geometry::Surface& surface,
                                                    const RecoveryMapParams& params, int shard,
                                                    int num_shards,
                                                    const RecoveryBuildOptions& options) {
  return pim::BuildShard(model, surface, BuilderParams(params), shard, num_shards, options);
}

absl::StatusOr<RecoveryMap> RecoveryMap::MergeShards(const robot::RobotModel& model,
                                                     const geometry::Surface& surface,
                                                     const RecoveryMapParams& params,
                                                     const std::vector<std::string>& parts,
                                                     const RecoveryBuildOptions& options) {
  return Wrapped(pim::MergeShards(model, surface, BuilderParams(params), parts, options), model,
                 surface);
}

absl::StatusOr<RecoveryAnswer> RecoveryMap::Plan(const RecoveryQuery& query) const {
  return AnswerRecoveryQuery(data_->roadmap, data_->model, data_->surface, query);
}

// Growth joins a resting start to the map: where it could not be steered onto it, or where
// what it was steered onto leads nowhere (the way up may pass by the start, where the samples
// did not reach). It cannot help a goal.
bool GrowthCouldHelp(const RecoveryPlan& plan) {
  return !plan.feasible && plan.start_settle.rests &&
         (plan.failure == Failure::kStart || plan.failure == Failure::kNoPath);
}

absl::StatusOr<RecoveryMap::GrownAnswer> RecoveryMap::PlanGrowing(
    const RecoveryQuery& query, const RecoveryGrowParams& params) const {
  absl::StatusOr<RecoveryAnswer> first = Plan(query);
  if (!first.ok()) return first.status();
  return GrowAfter(query, *std::move(first), params);
}

absl::StatusOr<RecoveryMap::GrownAnswer> RecoveryMap::GrowAfter(
    const RecoveryQuery& query, RecoveryAnswer planned, const RecoveryGrowParams& params) const {
  GrownAnswer out;
  out.answer = std::move(planned);
  const RecoveryPlan& plan = out.answer.plan;
  if (!GrowthCouldHelp(plan)) return out;
  RecoveryGrowth& growth = out.growth;
  growth.tried = true;
  growth.state = plan.start_settle.state;
  const std::string state = StateName(growth.state, data_->model.contact_names());
  absl::StatusOr<Growth> grown = GrowAround(
      data_->roadmap, data_->model, data_->surface, plan.start_settle.q, plan.start_settle.state,
      GrowParams{params.max_samples, params.links, params.rings}, query.stop);
  // A start that does not hold the build's margin under the build limits cannot join the map.
  if (absl::IsFailedPrecondition(grown.status())) {
    growth.reason = "the start cannot join the map: " + std::string(grown.status().message());
    return out;
  }
  if (!grown.ok()) return grown.status();
  growth.vertices_added = grown->vertices_added;
  growth.edges_added = grown->edges_added;
  if (grown->vertices_added == 0) {
    growth.reason = "no pose of " + state + " around the start could be joined to the map";
    return out;
  }
  auto map = std::make_shared<const RecoveryMap>(
      internal::RecoveryMapData::Wrap(std::move(grown->map), data_->model, data_->surface));
  absl::StatusOr<RecoveryAnswer> again = map->Plan(query);
  if (!again.ok()) return again.status();
  if (!again->plan.feasible) {
    growth.reason = "grown by " + std::to_string(growth.vertices_added) + " vertices in " + state +
                    ", the start still does not plan (" + again->plan.reason +
                    "); the growth is not kept";
    return out;
  }
  out.answer = *std::move(again);
  growth.grew = true;
  out.map = std::move(map);
  return out;
}

const RecoveryMapInfo& RecoveryMap::info() const { return data_->roadmap.info(); }
const robot::RobotModel& RecoveryMap::model() const { return data_->model; }
const geometry::Surface& RecoveryMap::surface() const { return data_->surface; }
int RecoveryMap::num_vertices() const { return static_cast<int>(data_->roadmap.vertices().size()); }
int RecoveryMap::num_edges() const { return static_cast<int>(data_->roadmap.edges().size()); }

GroundCoverage RecoveryMap::coverage() const {
  const RecoveryMapInfo& info = data_->roadmap.info();
  const ArcLattice lattice =
      LatticeFor(data_->surface, SamplingParams{info.lattice_step, info.coarsest_step});
  GroundCoverage out{lattice.positions(), std::vector<int>(lattice.positions().size(), 0)};
  if (out.positions.empty()) return out;
  const PoseChecker poses(data_->model, data_->surface, info.build_limits, info.stability_margin);
  for (const Vertex& v : data_->roadmap.vertices()) {
    for (double s : ArcLengths(poses, v.q, v.state)) {
      const auto above = std::lower_bound(out.positions.begin(), out.positions.end(), s);
      auto nearest = above == out.positions.end() ? above - 1 : above;
      if (above != out.positions.begin() && above != out.positions.end() &&
          s - *(above - 1) < *above - s) {
        nearest = above - 1;
      }
      ++out.contacts[nearest - out.positions.begin()];
    }
  }
  return out;
}

std::vector<StateSummary> RecoveryMap::states() const {
  const Roadmap& roadmap = data_->roadmap;
  std::vector<StateSummary> out;
  for (ContactState s = 0; s < (ContactState{1} << data_->model.num_contacts()); ++s) {
    const std::vector<int>& vertices = roadmap.VerticesIn(s);
    if (vertices.empty()) continue;
    StateSummary summary{s, static_cast<int>(vertices.size()), 0};
    for (int v : vertices) {
      const auto [begin, end] = roadmap.OutEdges(v);
      summary.edges += end - begin;
    }
    out.push_back(summary);
  }
  return out;
}

std::size_t RecoveryMap::memory_bytes() const {
  return data_->roadmap.memory_bytes() + kCopiesBytes;
}

std::string RecoveryMap::Serialize() const { return data_->roadmap.Serialize(); }

absl::StatusOr<RecoveryMap> RecoveryMap::Deserialize(std::string_view bytes,
                                                     const robot::RobotModel& model,
                                                     const geometry::Surface& surface) {
  absl::StatusOr<Roadmap> roadmap = Roadmap::Deserialize(bytes);
  if (!roadmap.ok()) return roadmap.status();
  if (absl::Status fits = CheckBuiltFor(*roadmap, model); !fits.ok()) return fits;
  return RecoveryMap(std::make_shared<const internal::RecoveryMapData>(
      internal::RecoveryMapData{*std::move(roadmap), model, surface}));
}

}  // namespace foothold::pim
