// foothold-build: builds a K-step or recovery map in this process (no daemon) and writes it
// as a map artifact (storage/artifact.h). See build_args.cc for the command line.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>
#include <vector>

#include "builder/build_args.h"
#include "core/geometry/surface_json.h"
#include "core/robot/urdf_import.h"
#include "server/map_kinds.h"
#include "server/recovery_kind.h"
#include "server/validate.h"
#include "storage/artifact.h"

namespace {

using foothold::builder::BuildArgs;

constexpr int kBuilt = 0, kFailed = 1, kUsage = 2;
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void OnSignal(int signo) {
  g_signal.store(signo);
  g_stop.store(true);
}

int Fail(int code, const std::string& message) {
  std::cerr << "foothold-build: " << message << "\n";
  return code;
}

absl::StatusOr<std::string> ReadInput(const std::string& flag, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return absl::InvalidArgumentError(flag + " " + path + " is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(flag + " " + path + ": cannot read it");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) return absl::InvalidArgumentError(flag + " " + path + " is empty");
  return text.str();
}

// The surface, robot and parameters as footholdd would hold them after registering the files.
struct Inputs {
  foothold::storage::MapArtifact artifact;  // everything but the blob and statistics
  foothold::server::KindInputs kind;
  foothold::storage::MapSpec spec;
};

// The registered form of the inputs (canonical surface JSON and sidecar), and the build's
// inputs parsed from that form, as the daemon builds from what it stored.
absl::Status SetInputs(const std::string& surface_text, const std::string& urdf,
                       const std::string& contacts, Inputs& in) {
  absl::StatusOr<foothold::geometry::Surface> surface =
      foothold::geometry::ParseSurfaceJson(surface_text);
  if (!surface.ok())
    return absl::InvalidArgumentError("--surface: " + std::string(surface.status().message()));
  in.artifact.surface_name = surface->name();
  in.artifact.surface_json = foothold::geometry::SurfaceToJson(*surface);
  absl::StatusOr<foothold::geometry::Surface> canonical =
      foothold::geometry::ParseSurfaceJson(in.artifact.surface_json);
  if (!canonical.ok()) return canonical.status();
  in.kind.surface = std::make_shared<const foothold::geometry::Surface>(*std::move(canonical));
  std::shared_ptr<const foothold::robot::RobotModel> robot;
  if (!urdf.empty()) {
    absl::StatusOr<foothold::robot::RobotModel> model = foothold::robot::ParseRobot(urdf, contacts);
    if (!model.ok())
      return absl::InvalidArgumentError("--urdf/--contacts: " +
                                        std::string(model.status().message()));
    in.artifact.robot_name = model->name();
    in.artifact.robot_urdf = urdf;
    in.artifact.robot_contacts_json = nlohmann::json::parse(contacts).dump();
    robot = std::make_shared<const foothold::robot::RobotModel>(*std::move(model));
  }
  in.kind.robot = [robot](std::string_view name)
      -> absl::StatusOr<std::shared_ptr<const foothold::robot::RobotModel>> {
    if (robot && robot->name() == name) return robot;
    return absl::NotFoundError("robot '" + std::string(name) +
                               "' is not the one given with --urdf");
  };
  return absl::OkStatus();
}

absl::StatusOr<Inputs> LoadInputs(BuildArgs& args) {
  Inputs in;
  absl::StatusOr<std::string> surface_text = ReadInput("--surface", args.surface_path);
  if (!surface_text.ok()) return surface_text.status();
  std::string urdf, contacts;
  if (args.kind == "recovery") {
    absl::StatusOr<std::string> u = ReadInput("--urdf", args.urdf_path);
    if (!u.ok()) return u.status();
    absl::StatusOr<std::string> c = ReadInput("--contacts", args.contacts_path);
    if (!c.ok()) return c.status();
    urdf = *u;
    contacts = *c;
  }
  if (absl::Status st = SetInputs(*surface_text, urdf, contacts, in); !st.ok()) {
    return absl::Status(st.code(), args.surface_path + ": " + std::string(st.message()));
  }
  if (args.kind == "recovery") args.spec.mutable_recovery()->set_robot(in.artifact.robot_name);
  // A map's memory as footholdd's default; no time limit: an offline (or sharded) build may run
  // long.
  absl::StatusOr<foothold::storage::MapSpec> spec = foothold::server::SpecFromProto(
      args.spec, in.kind, foothold::server::MapLimits{std::size_t{2} << 30, 0.0});
  if (!spec.ok()) return spec.status();
  in.spec = *spec;
  in.artifact.spec = *spec;
  in.artifact.name = args.name;
  return in;
}

// The shards' inputs, once every file is checked to belong to the same build, whole.
absl::StatusOr<Inputs> LoadShards(const BuildArgs& args, std::vector<std::string>& parts) {
  std::vector<foothold::storage::ShardFile> shards;
  for (const std::string& path : args.shard_paths) {
    absl::StatusOr<std::string> bytes = ReadInput("shard", path);
    if (!bytes.ok()) return bytes.status();
    absl::StatusOr<foothold::storage::ShardFile> shard = foothold::storage::DecodeShardFile(*bytes);
    if (!shard.ok())
      return absl::Status(shard.status().code(),
                          path + ": " + std::string(shard.status().message()));
    shards.push_back(*std::move(shard));
  }
  const foothold::storage::MapArtifact& first = shards[0].artifact;
  const std::string key = foothold::storage::BuildKey(
      first.spec, foothold::storage::SurfaceHash(first), foothold::storage::RobotHash(first));
  const int n = shards[0].num_shards;
  std::vector<std::string> by_index(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const foothold::storage::ShardFile& s = shards[k];
    const std::string& path = args.shard_paths[k];
    const std::string other =
        foothold::storage::BuildKey(s.artifact.spec, foothold::storage::SurfaceHash(s.artifact),
                                    foothold::storage::RobotHash(s.artifact));
    if (other != key || s.artifact.name != first.name) {
      return absl::InvalidArgumentError(path + " is a shard of another build than " +
                                        args.shard_paths[0] +
                                        " (other inputs, parameters or name)");
    }
    if (s.num_shards != n) {
      return absl::InvalidArgumentError(path + " is shard " + std::to_string(s.shard) + "/" +
                                        std::to_string(s.num_shards) + ", " + args.shard_paths[0] +
                                        " is of " + std::to_string(n) + " shards");
    }
    if (!by_index[static_cast<std::size_t>(s.shard)].empty()) {
      return absl::InvalidArgumentError("shard " + std::to_string(s.shard) + "/" +
                                        std::to_string(n) + " is given twice (" + path + ")");
    }
    by_index[static_cast<std::size_t>(s.shard)] = s.artifact.blob;
  }
  for (int i = 0; i < n; ++i) {
    if (by_index[static_cast<std::size_t>(i)].empty()) {
      return absl::InvalidArgumentError("shard " + std::to_string(i) + "/" + std::to_string(n) +
                                        " is missing");
    }
  }
  Inputs in;
  if (absl::Status st =
          SetInputs(first.surface_json, first.robot_urdf, first.robot_contacts_json, in);
      !st.ok())
    return st;
  in.spec = first.spec;
  in.artifact.spec = first.spec;
  in.artifact.name = first.name;
  parts = std::move(by_index);
  return in;
}

absl::Status CheckOutput(const std::string& path) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec))
    return absl::InvalidArgumentError("--out " + path + " is a directory");
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
  if (!std::filesystem::is_directory(dir, ec)) {
    return absl::InvalidArgumentError("--out " + path + ": directory " + dir.string() +
                                      " does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0)
    return absl::InvalidArgumentError("--out " + path + ": cannot write in " + dir.string());
  return absl::OkStatus();
}

// Whole or not at all: a temporary file beside the target, renamed over it.
absl::Status WriteWhole(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      return absl::UnavailableError("--out " + path + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    return absl::UnavailableError("--out " + path + ": " + ec.message());
  }
  return absl::OkStatus();
}

// Progress on a terminal only: one line rewritten in place, at whole percents.
std::function<void(double)> ProgressLine(bool show) {
  if (!show) return {};
  auto last = std::make_shared<int>(-1);
  return [last](double f) {
    const int pct = static_cast<int>(100.0 * f);
    if (pct == *last) return;
    *last = pct;
    std::fprintf(stderr, "\rfoothold-build: building %3d%%", pct);
    std::fflush(stderr);
  };
}

// The file to write: a build shard, or a map artifact (built whole or merged from `parts`).
absl::StatusOr<std::string> Run(const BuildArgs& args, Inputs& in,
                                const std::vector<std::string>& parts,
                                const foothold::server::BuildControl& control) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto* recovery = std::get_if<foothold::storage::RecoverySpec>(&in.spec);
  if (args.shard >= 0) {
    absl::StatusOr<std::string> part = foothold::server::recovery_kind::BuildShard(
        in.kind, *recovery, control, args.shard, args.num_shards);
    if (!part.ok()) return part.status();
    in.artifact.blob = *std::move(part);
    in.artifact.build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return foothold::storage::EncodeShardFile({in.artifact, args.shard, args.num_shards});
  }
  absl::StatusOr<foothold::server::BuiltMap> built =
      args.kind == "merge"
          ? foothold::server::recovery_kind::BuildOrMerge(in.kind, *recovery, control, &parts)
          : foothold::server::BuildMap(in.kind, in.spec, control);
  if (!built.ok()) return built.status();
  in.artifact.blob = std::move(built->blob);
  in.artifact.stats_json = built->stats_json;
  in.artifact.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return foothold::storage::EncodeArtifact(in.artifact);
}

}  // namespace

int main(int argc, char** argv) {
  absl::StatusOr<BuildArgs> args = foothold::builder::ParseBuildArgs({argv + 1, argv + argc});
  if (!args.ok()) return Fail(kUsage, std::string(args.status().message()));
  if (args->help) {
    std::cout << foothold::builder::kUsage;
    return kBuilt;
  }
  if (absl::Status name = foothold::server::ValidateName("--name", args->name); !name.ok()) {
    return Fail(kUsage, std::string(name.message()));
  }
  if (absl::Status out = CheckOutput(args->out_path); !out.ok())
    return Fail(kUsage, std::string(out.message()));
  std::vector<std::string> parts;
  absl::StatusOr<Inputs> in = args->kind == "merge" ? LoadShards(*args, parts) : LoadInputs(*args);
  if (!in.ok()) return Fail(kUsage, std::string(in.status().message()));
  if (args->kind == "merge" && !std::holds_alternative<foothold::storage::RecoverySpec>(in->spec)) {
    return Fail(kUsage, "only recovery builds are sharded");
  }

  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);

  const bool terminal = !args->quiet && ::isatty(STDERR_FILENO);
  foothold::server::BuildControl control;
  control.progress = ProgressLine(terminal);
  control.stop.WithPredicate([] { return g_stop.load(); }, "a signal");
  control.max_bytes = std::size_t{2} << 30;
  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<std::string> bytes = Run(*args, *in, parts, control);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (terminal) std::fprintf(stderr, "\n");
  if (g_stop.load()) {
    return Fail(kFailed, std::string("stopped by ") +
                             (g_signal.load() == SIGINT ? "SIGINT" : "SIGTERM") +
                             "; nothing written");
  }
  if (!bytes.ok()) return Fail(kFailed, "build failed: " + std::string(bytes.status().message()));
  if (absl::Status st = WriteWhole(args->out_path, *bytes); !st.ok())
    return Fail(kFailed, std::string(st.message()));
  std::cout << "wrote " << args->out_path << ": " << args->kind << " " << in->artifact.name << ", "
            << bytes->size() << " bytes, content id "
            << foothold::storage::ContentId(in->artifact).substr(0, 12) << ", " << seconds
            << " s\n";
  return kBuilt;
}
