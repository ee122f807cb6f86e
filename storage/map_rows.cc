#include "storage/map_rows.h"

#include <algorithm>
#include <string>

#include "storage/sha256.h"

namespace foothold::storage::internal {

absl::Status InsertBlobChunks(Db& db, int64_t map_id, std::string_view blob,
                              std::size_t chunk_bytes) {
  absl::StatusOr<Stmt> insert =
      db.Prepare("INSERT INTO map_blobs (map_id, seq, data) VALUES (?1, ?2, ?3)");
  if (!insert.ok()) return insert.status();
  const std::size_t chunk = std::max<std::size_t>(1, chunk_bytes);
  int64_t seq = 0;
  std::size_t off = 0;
  do {
    insert->Reset();
    insert->Bind(1, map_id).Bind(2, seq++).BindBlob(3, blob.substr(off, chunk));
    if (absl::Status st = insert->Run(); !st.ok()) return st;
    off += chunk;
  } while (off < blob.size());
  return absl::OkStatus();
}

absl::Status InsertVersionRow(Db& db, int64_t map_id, std::string_view blob,
                              const VersionFacts& facts) {
  absl::StatusOr<Stmt> insert = db.Prepare(
      "INSERT INTO map_versions (map_id, version, origin, note, blob_bytes, blob_sha256, "
      "stats_json, vertices_added, edges_added, created_ms) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  if (!insert.ok()) return insert.status();
  const std::string sha = Sha256Hex(blob);
  // An empty view may have no data, which SQLite would store as NULL.
  auto text = [](std::string_view v) { return v.empty() ? std::string_view("") : v; };
  insert->Bind(1, map_id)
      .Bind(2, facts.version)
      .Bind(3, text(facts.origin))
      .Bind(4, text(facts.note))
      .Bind(5, static_cast<int64_t>(blob.size()))
      .Bind(6, std::string_view(sha))
      .Bind(7, text(facts.stats_json))
      .Bind(8, facts.vertices_added)
      .Bind(9, facts.edges_added)
      .Bind(10, facts.created_ms);
  return insert->Run();
}

}  // namespace foothold::storage::internal
