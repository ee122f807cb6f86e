// foothold-build's command line: what to build (a wire MapSpec, validated later exactly as
// footholdd validates it) and from which files.
#ifndef FOOTHOLD_BUILDER_BUILD_ARGS_H_
#define FOOTHOLD_BUILDER_BUILD_ARGS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "foothold/v1/maps.pb.h"

namespace foothold::builder {

struct BuildArgs {
  std::string kind;  // "recovery", "kstep" or "merge"
  std::string urdf_path;
  std::string contacts_path;
  std::string surface_path;
  std::string out_path;
  std::string name;  // the map's name in the artifact; default: the --out file's stem
  v1::MapSpec spec;  // the robot is filled in from the URDF
  // --shard I/N (recovery): build shard I (0-based) of N; -1 when not sharded.
  int shard = -1;
  int num_shards = 0;
  std::vector<std::string> shard_paths;  // merge: the shard files
  bool quiet = false;
  bool help = false;
};

// InvalidArgument naming the flag, for anything wrong on the command line.
absl::StatusOr<BuildArgs> ParseBuildArgs(const std::vector<std::string>& args);

extern const char kUsage[];

}  // namespace foothold::builder

#endif  // FOOTHOLD_BUILDER_BUILD_ARGS_H_
