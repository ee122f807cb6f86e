// Writes the binary seeds of tests/fuzz/corpus (map blobs and request protos), from the real
// code: `build/bin/fuzz_make_seeds tests/fuzz/corpus`. Text seeds (JSON, URDF) are files of
// the repository, copied by hand; fuzz_recovery_blob/skeleton5_small_v1 and _v2 are the same
// map in the formats before the stability margin (version 1) and before the robot's
// fingerprint (version 2), both still read; _adaptive is it in version 4 (an adaptive lattice).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/surface_json.h"
#include "core/kstep/map.h"
#include "core/pim/internal/builder.h"
#include "core/pim/internal/recovery_map_data.h"
#include "core/robot/skeleton5.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "foothold/v1/registry.pb.h"

namespace {

using namespace foothold;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const std::filesystem::path& dir, const std::string& name, const std::string& bytes) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

void Requests(const std::filesystem::path& dir) {
  v1::PlanRequest plan;
  plan.set_map("getup");
  plan.mutable_recovery()->set_start_named("prone");
  (*plan.mutable_recovery()->mutable_torque_limits())["elbow"] = 25;
  Write(dir, "plan_recovery", std::string(1, '\0') + plan.SerializeAsString());
  plan.mutable_recovery()->set_resolution(0.05);
  plan.mutable_recovery()->set_upright_tolerance_deg(30);
  Write(dir, "plan_recovery_params", std::string(1, '\0') + plan.SerializeAsString());
  v1::PlanRequest k;
  k.set_map("room");
  k.mutable_kstep()->mutable_start()->set_x(1);
  k.mutable_kstep()->mutable_start()->set_y(1);
  k.mutable_kstep()->mutable_direction()->set_x(1);
  k.mutable_kstep()->mutable_direction()->set_y(0.3);
  Write(dir, "plan_kstep", std::string(1, '\4') + k.SerializeAsString());
  v1::BuildMapRequest build;
  build.set_name("getup");
  build.set_surface("flat");
  build.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  build.mutable_spec()->mutable_recovery()->set_lattice_step(0.3);
  (*build.mutable_spec()->mutable_recovery()->mutable_build_limits())["knee"] = 50;
  Write(dir, "build_recovery", std::string(1, '\1') + build.SerializeAsString());
  v1::BuildMapRequest room;
  room.set_name("room");
  room.set_surface("thesis-room");
  room.mutable_spec()->mutable_kstep()->set_ds(0.5);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_x(8.5);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->mutable_center()->set_y(1.0);
  room.mutable_spec()->mutable_kstep()->mutable_goal()->set_radius(0.5);
  Write(dir, "build_kstep", std::string(1, '\5') + room.SerializeAsString());
  v1::AddSurfaceRequest surface;
  surface.set_json(Read(FOOTHOLD_DEPLOY_DIR "/surfaces/flat.json"));
  surface.set_name("ground");
  Write(dir, "add_surface", std::string(1, '\2') + surface.SerializeAsString());
  v1::AddRobotRequest robot;
  robot.set_urdf(Read(FOOTHOLD_DEPLOY_DIR "/robots/skeleton5.urdf"));
  robot.set_contacts_json(Read(FOOTHOLD_DEPLOY_DIR "/robots/skeleton5.contacts.json"));
  Write(dir, "add_robot", std::string(1, '\3') + robot.SerializeAsString());
}

// The part of `map` a breadth-first walk from its busiest vertex reaches in `keep` vertices,
// with the edges among them: a real map, small enough for a seed the fuzzer mutates quickly.
pim::Roadmap Part(const pim::Roadmap& map, std::size_t keep) {
  int start = 0;
  for (int v = 0; v < static_cast<int>(map.vertices().size()); ++v) {
    const auto [begin, end] = map.OutEdges(v);
    const auto [best_begin, best_end] = map.OutEdges(start);
    if (end - begin > best_end - best_begin) start = v;
  }
  std::vector<int> order{start}, index(map.vertices().size(), -1);
  index[start] = 0;
  for (std::size_t i = 0; i < order.size() && order.size() < keep; ++i) {
    const auto [begin, end] = map.OutEdges(order[i]);
    for (int e = begin; e < end && order.size() < keep; ++e) {
      const int to = map.edges()[e].to;
      if (index[to] >= 0) continue;
      index[to] = static_cast<int>(order.size());
      order.push_back(to);
    }
  }
  std::vector<pim::Vertex> vertices;
  for (int v : order) vertices.push_back(map.vertices()[v]);
  std::vector<pim::Edge> edges;
  for (const pim::Edge& e : map.edges()) {
    if (index[e.from] < 0 || index[e.to] < 0) continue;
    edges.push_back(e);
    edges.back().from = index[e.from];
    edges.back().to = index[e.to];
    if (edges.back().path.size() > 2) edges.back().path.resize(2);  // a path's form, not its length
  }
  return pim::Roadmap(map.info(), std::move(vertices), std::move(edges));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR\n";
    return 2;
  }
  const std::filesystem::path corpus = argv[1];
  const geometry::Surface room =
      *geometry::ParseSurfaceJson(Read(FOOTHOLD_DEPLOY_DIR "/surfaces/thesis-room.json"));
  for (double ds : {2.0, 1.0}) {
    kstep::MapParams p;
    p.ds = ds;
    p.goal.center = geometry::Vec2(8.5, 1.0);
    p.goal.radius = 0.5;
    Write(corpus / "fuzz_kstep_blob", "room_ds" + std::to_string(static_cast<int>(ds * 10)),
          kstep::Map::Build(room, p)->Serialize());
  }
  // A small recovery map of skeleton5 (few samples per state, one posture each), cut down.
  const robot::RobotModel model = *robot::skeleton5::Load(FOOTHOLD_DEPLOY_DIR);
  const geometry::Surface flat =
      *geometry::ParseSurfaceJson(Read(FOOTHOLD_DEPLOY_DIR "/surfaces/flat.json"));
  pim::RecoveryBuildParams p;
  p.sampling.step = 2.0;
  p.sampling.max_per_state = 2;
  p.select.per_sample = 1;
  p.select.random_candidates = 0;
  p.threads = 1;
  const pim::Roadmap part = Part(*pim::BuildRoadmap(model, flat, p), 12);
  // Through the facade, as a service stores it: with skeleton5's fingerprint.
  const std::string blob = pim::internal::RecoveryMapData::Wrap(part, model, flat).Serialize();
  Write(corpus / "fuzz_recovery_blob", "skeleton5_small", blob);
  // The same graph recorded as on an adaptive lattice: format 4, with its coarsest step.
  pim::RecoveryMapInfo adaptive = part.info();
  adaptive.coarsest_step = 2.0 * p.sampling.step;
  Write(corpus / "fuzz_recovery_blob", "skeleton5_small_adaptive",
        pim::internal::RecoveryMapData::Wrap(pim::Roadmap(adaptive, part.vertices(), part.edges()),
                                             model, flat)
            .Serialize());
  Requests(corpus / "fuzz_requests");
  std::cout << "seeds written; the recovery blob is " << blob.size() << " bytes ("
            << part.vertices().size() << " vertices, " << part.edges().size() << " edges)\n";
  return 0;
}
