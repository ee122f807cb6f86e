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
  const std::string sha =
      facts.blob_sha256.empty() ? Sha256Hex(blob) : std::string(facts.blob_sha256);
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

absl::StatusOr<std::string> ReadBlob(Db& db, int64_t map_id, std::size_t size_hint) {
  absl::StatusOr<Stmt> chunks =
      db.Prepare("SELECT data FROM map_blobs WHERE map_id = ?1 ORDER BY seq");
  if (!chunks.ok()) return chunks.status();
  chunks->Bind(1, map_id);
  std::string blob;
  blob.reserve(size_hint);
  while (true) {
    absl::StatusOr<bool> next = chunks->Step();
    if (!next.ok()) return next.status();
    if (!*next) break;
    blob += chunks->ColumnBlob(0);
  }
  return blob;
}

absl::Status HashUnhashedVersion(Db& db, int64_t map_id, int64_t version) {
  absl::StatusOr<Stmt> row =
      db.Prepare("SELECT blob_sha256 FROM map_versions WHERE map_id = ?1 AND version = ?2");
  if (!row.ok()) return row.status();
  row->Bind(1, map_id).Bind(2, version);
  absl::StatusOr<bool> found = row->Step();
  if (!found.ok()) return found.status();
  if (!*found || !row->ColumnText(0).empty()) return absl::OkStatus();
  absl::StatusOr<std::string> blob = ReadBlob(db, map_id);
  if (!blob.ok()) return blob.status();
  absl::StatusOr<Stmt> update =
      db.Prepare("UPDATE map_versions SET blob_sha256 = ?3 WHERE map_id = ?1 AND version = ?2");
  if (!update.ok()) return update.status();
  const std::string sha = Sha256Hex(*blob);
  update->Bind(1, map_id).Bind(2, version).Bind(3, std::string_view(sha));
  return update->Run();
}

}  // namespace foothold::storage::internal
