// Map artifacts in the daemon: a ready map out of the store as an artifact file, and an
// artifact verified and published into the store (storage/artifact.h has the format).
#ifndef FOOTHOLD_SERVER_MAP_ARTIFACT_H_
#define FOOTHOLD_SERVER_MAP_ARTIFACT_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "server/map_manager.h"
#include "storage/artifact.h"
#include "storage/store.h"

namespace foothold::server {

// The artifact of ready map `name`: NotFound, or FailedPrecondition when it is not ready.
absl::StatusOr<storage::MapArtifact> ArtifactOf(storage::Store& store, std::string_view name);

struct Imported {
  storage::ImportMapResult result;
  std::string content_id;
};

// Decodes `bytes` (checksum, layout), checks that the surface and robot parse and that the map
// loads against them, then publishes it under `name` (empty: the artifact's own) and indexes
// it in `maps`. Nothing is written unless every check passes.
absl::StatusOr<Imported> ImportArtifact(storage::Store& store, MapManager& maps,
                                        std::string_view bytes, std::string name);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_ARTIFACT_H_
