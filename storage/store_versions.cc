// Store::PublishVersion and Store::ListMapVersions: the versions of a ready map (see store.h).
#include "absl/strings/str_cat.h"
#include "storage/clock.h"
#include "storage/map_rows.h"
#include "storage/sha256.h"
#include "storage/store.h"

namespace foothold::storage {

absl::StatusOr<MapRow> Store::PublishVersion(int64_t map_id, const GrownVersion& grown) {
  const std::string blob_sha = Sha256Hex(grown.blob);  // before the lock, as imports do
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<Stmt> current = db_.Prepare("SELECT state, version FROM maps WHERE id = ?1");
  if (!current.ok()) return current.status();
  current->Bind(1, map_id);
  absl::StatusOr<bool> found = current->Step();
  if (!found.ok()) return found.status();
  if (!*found) {
    return absl::FailedPreconditionError(
        absl::StrCat("map id ", map_id, " no longer exists; its growth is not stored"));
  }
  if (current->ColumnText(0) != "ready" || current->ColumnInt(1) != grown.grown_from) {
    return absl::FailedPreconditionError(absl::StrCat(
        "map id ", map_id, " is ", current->ColumnText(0), " at version ", current->ColumnInt(1),
        ", not ready at version ", grown.grown_from, "; its growth is not stored"));
  }
  const int64_t version = grown.grown_from + 1;
  // The blob about to be replaced keeps a record of what it was, if its version has none yet.
  if (absl::Status st = internal::HashUnhashedVersion(db_, map_id, grown.grown_from); !st.ok()) {
    return st;
  }
  absl::StatusOr<Stmt> drop = db_.Prepare("DELETE FROM map_blobs WHERE map_id = ?1");
  if (!drop.ok()) return drop.status();
  drop->Bind(1, map_id);
  if (absl::Status st = drop->Run(); !st.ok()) return st;
  if (absl::Status st =
          internal::InsertBlobChunks(db_, map_id, grown.blob, options_.blob_chunk_bytes);
      !st.ok()) {
    return st;
  }
  absl::StatusOr<Stmt> update =
      db_.Prepare("UPDATE maps SET version = ?2, blob_bytes = ?3, stats_json = ?4 WHERE id = ?1");
  if (!update.ok()) return update.status();
  update->Bind(1, map_id)
      .Bind(2, version)
      .Bind(3, static_cast<int64_t>(grown.blob.size()))
      .Bind(4, grown.stats_json);
  if (absl::Status st = update->Run(); !st.ok()) return st;
  if (absl::Status st = internal::InsertVersionRow(db_, map_id, grown.blob,
                                                   {.version = version,
                                                    .origin = "grown",
                                                    .note = grown.note,
                                                    .stats_json = grown.stats_json,
                                                    .vertices_added = grown.vertices_added,
                                                    .edges_added = grown.edges_added,
                                                    .created_ms = NowMs(),
                                                    .blob_sha256 = blob_sha});
      !st.ok()) {
    return st;
  }
  absl::StatusOr<MapRow> row = QueryOneMap("WHERE m.id = ?1", map_id, "");
  if (!row.ok()) return row.status();
  if (absl::Status st = txn->Commit(); !st.ok()) return st;
  return row;
}

absl::StatusOr<std::vector<MapVersionRow>> Store::ListMapVersions(int64_t map_id) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> list = db_.Prepare(
      "SELECT version, origin, note, blob_bytes, blob_sha256, stats_json, vertices_added, "
      "edges_added, created_ms FROM map_versions WHERE map_id = ?1 ORDER BY version");
  if (!list.ok()) return list.status();
  list->Bind(1, map_id);
  std::vector<MapVersionRow> out;
  while (true) {
    absl::StatusOr<bool> row = list->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    out.push_back(MapVersionRow{list->ColumnInt(0), list->ColumnText(1), list->ColumnText(2),
                                list->ColumnInt(3), list->ColumnText(4), list->ColumnText(5),
                                list->ColumnInt(6), list->ColumnInt(7), list->ColumnInt(8)});
  }
  return out;
}

}  // namespace foothold::storage
