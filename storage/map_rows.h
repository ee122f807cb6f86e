// The rows that hold one version of a map: its blob in chunks (map_blobs) and its line of
// history (map_versions). Shared by every path that publishes a map (store.cc, store_import.cc,
// store_versions.cc); each call runs inside the caller's transaction.
#ifndef FOOTHOLD_STORAGE_MAP_ROWS_H_
#define FOOTHOLD_STORAGE_MAP_ROWS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "storage/sqlite.h"

namespace foothold::storage::internal {

// Writes `blob` as chunks of at most `chunk_bytes` (one empty chunk for an empty blob).
absl::Status InsertBlobChunks(Db& db, int64_t map_id, std::string_view blob,
                              std::size_t chunk_bytes);

// What one version row records beyond the blob itself.
struct VersionFacts {
  int64_t version = 1;
  std::string_view origin;  // "built", "imported", "grown"
  std::string_view note;    // for people: what changed
  std::string_view stats_json = "{}";
  int64_t vertices_added = 0;
  int64_t edges_added = 0;
  int64_t created_ms = 0;
  // The blob's SHA-256 when the caller has it (hashed before taking the store's lock); empty:
  // hashed here.
  std::string_view blob_sha256;
};
// Records `facts` and the blob's size and SHA-256 as a version of map `map_id`.
absl::Status InsertVersionRow(Db& db, int64_t map_id, std::string_view blob,
                              const VersionFacts& facts);

// Map `map_id`'s stored blob, its chunks joined (`size_hint`: the bytes expected, reserved).
absl::StatusOr<std::string> ReadBlob(Db& db, int64_t map_id, std::size_t size_hint = 0);

// Gives version `version` of map `map_id` the SHA-256 of the stored blob when its row has none
// (versions recorded before hashes were kept, schema migration 3). Called before that blob is
// replaced, so that an artifact of it is still recognised as held (store_import.cc).
absl::Status HashUnhashedVersion(Db& db, int64_t map_id, int64_t version);

}  // namespace foothold::storage::internal

#endif  // FOOTHOLD_STORAGE_MAP_ROWS_H_
