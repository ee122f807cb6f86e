// libFuzzer: the request handlers' work fed decoded protos, without the network: what
// footholdd does with a PlanRequest (on a real K-step and a real recovery map), a
// BuildMapRequest (validation and the size pre-check), an AddSurfaceRequest and an
// AddRobotRequest. The first byte picks the message, the rest is its wire form. Every request
// is answered (a plan or a status with a message); nothing throws, nothing crashes, and no
// answer takes more than its deadline.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/geometry/surface_json.h"
#include "core/kstep/map.h"
#include "core/pim/recovery_map.h"
#include "core/robot/skeleton5.h"
#include "core/robot/urdf_import.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "foothold/v1/registry.pb.h"
#include "google/protobuf/stubs/logging.h"
#include "server/map_kinds.h"
#include "server/validate.h"

namespace {

using namespace foothold;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct World {
  std::shared_ptr<const geometry::Surface> room, flat;
  std::shared_ptr<const robot::RobotModel> robot;
  std::unique_ptr<server::AnyMap> kstep, recovery;
};

const World& TheWorld() {
  static const World* world = [] {
    auto* w = new World;
    w->room = std::make_shared<const geometry::Surface>(
        *geometry::ParseSurfaceJson(Read(FOOTHOLD_DEPLOY_DIR "/surfaces/thesis-room.json")));
    w->flat = std::make_shared<const geometry::Surface>(
        *geometry::ParseSurfaceJson(Read(FOOTHOLD_DEPLOY_DIR "/surfaces/flat.json")));
    w->robot =
        std::make_shared<const robot::RobotModel>(*robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR));
    kstep::MapParams k;
    k.ds = 1.0;
    k.goal.center = geometry::Vec2(8.5, 1.0);
    k.goal.radius = 0.5;
    w->kstep = std::make_unique<server::AnyMap>(std::in_place_type<kstep::Map>,
                                                *kstep::Map::Build(*w->room, k));
    // The recovery map is the seed of fuzz_recovery_blob (a real skeleton5 map on flat, cut
    // down by make_seeds.cc): building one under the sanitizers takes 15 s of a 20 s smoke run.
    absl::StatusOr<pim::RecoveryMap> map = pim::RecoveryMap::Deserialize(
        Read(FOOTHOLD_FUZZ_CORPUS_DIR "/fuzz_recovery_blob/skeleton5_small"), *w->robot, *w->flat);
    if (!map.ok()) std::abort();
    w->recovery =
        std::make_unique<server::AnyMap>(std::in_place_type<pim::RecoveryMap>, *std::move(map));
    return w;
  }();
  return *world;
}

void Answered(const absl::Status& s) {
  if (!s.ok() && s.message().empty()) std::abort();
}

void Plan(const World& w, const v1::PlanRequest& request) {
  Answered(server::ValidateName("map", request.map()));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  const server::AnyMap& map = request.map() == "room" ? *w.kstep : *w.recovery;
  absl::StatusOr<v1::PlanResponse> plan =
      server::Plan(map, request, Termination().WithDeadline(deadline));
  Answered(plan.status());
  if (std::chrono::steady_clock::now() > deadline + std::chrono::seconds(1)) std::abort();
}

void Build(const World& w, const v1::BuildMapRequest& request) {
  server::KindInputs inputs{
      request.surface() == "flat" ? w.flat : w.room,
      [&w](std::string_view name) -> absl::StatusOr<std::shared_ptr<const robot::RobotModel>> {
        if (name == "skeleton5") return w.robot;
        return absl::NotFoundError("robot is not registered");
      }};
  Answered(
      server::SpecFromProto(request.spec(), inputs, server::MapLimits{64 << 20, 600.0}).status());
}

}  // namespace

// protobuf logs every string field that is not UTF-8 as it refuses the message; footholdd's
// interceptor answers those (server/undecodable.h), here they are only noise.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(
      [](google::protobuf::LogLevel, const char*, int, const std::string&) {});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const World& w = TheWorld();
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0: {
      v1::PlanRequest request;
      if (request.ParseFromString(bytes)) Plan(w, request);
      break;
    }
    case 1: {
      v1::BuildMapRequest request;
      if (request.ParseFromString(bytes)) Build(w, request);
      break;
    }
    case 2: {
      v1::AddSurfaceRequest request;
      if (!request.ParseFromString(bytes)) break;
      absl::StatusOr<geometry::Surface> s = geometry::ParseSurfaceJson(request.json());
      Answered(s.status());
      if (s.ok() && !request.name().empty())
        Answered(geometry::MakeSurface(request.name(), s->loops()).status());
      break;
    }
    default: {
      v1::AddRobotRequest request;
      if (request.ParseFromString(bytes)) {
        Answered(robot::ParseRobot(request.urdf(), request.contacts_json()).status());
      }
      break;
    }
  }
  return 0;
}
