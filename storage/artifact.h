// A map artifact: one ready map with everything needed to serve it elsewhere (its surface,
// its robot, its parameters, statistics and the stored blob), as an immutable file.
//
// Layout (all integers little-endian):
//   "FOOTHOLD-MAP 1\n"                      15 bytes, the format and its version
//   header length H                          8 bytes
//   header                                   H bytes of canonical JSON (sorted keys)
//   blob                                     header.blob_bytes bytes
//   "SHA256 " + 64 hex digits + "\n"         72 bytes: SHA-256 of every byte before it
// The content id names the map, not the file: SHA-256 of its build key (kind, parameters,
// surface and robot by content) and of the blob, so equal maps have equal ids wherever they
// were built or named.
#ifndef FOOTHOLD_STORAGE_ARTIFACT_H_
#define FOOTHOLD_STORAGE_ARTIFACT_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "storage/map_spec.h"

namespace foothold::storage {

struct MapArtifact {
  std::string name;  // the map's name where it was made (the import's default)
  std::string surface_name;
  std::string surface_json;  // canonical, as registered
  std::string robot_name;    // empty for kinds without a robot
  std::string robot_urdf;
  std::string robot_contacts_json;
  MapSpec spec;
  std::string stats_json = "{}";
  double build_seconds = 0.0;
  std::string blob;
};

// The registered inputs' content hashes, as storage computes them.
std::string SurfaceHash(const MapArtifact& artifact);
std::string RobotHash(const MapArtifact& artifact);  // "" without a robot
std::string ContentId(const MapArtifact& artifact);

std::string EncodeArtifact(const MapArtifact& artifact);
// A shard of a sharded build (foothold-build --shard): the same layout under the magic
// "FOOTHOLD-SHARD 1\n", the blob being the shard's part and the header also holding its index
// and the shard count. Never importable as a map.
struct ShardFile {
  MapArtifact artifact;
  int shard = 0;
  int num_shards = 1;
};
std::string EncodeShardFile(const ShardFile& shard);
absl::StatusOr<ShardFile> DecodeShardFile(std::string_view bytes);
// DataLoss for a truncated or corrupt file (saying which), InvalidArgument for bytes that are
// not an artifact at all or of a newer format.
absl::StatusOr<MapArtifact> DecodeArtifact(std::string_view bytes);

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_ARTIFACT_H_
