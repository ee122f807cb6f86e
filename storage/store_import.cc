// Store::ImportMap: a map artifact published in one transaction (see store.h).
#include <algorithm>

#include "absl/strings/str_cat.h"
#include "storage/clock.h"
#include "storage/map_rows.h"
#include "storage/sha256.h"
#include "storage/store.h"

namespace foothold::storage {
namespace {

struct Input {
  std::string_view what;   // "surface", "robot"
  std::string_view table;  // its table
  std::string_view name;
  std::string hash;
};

// The row id of `input` by name: inserted by `insert` when absent, AlreadyExists when the name
// holds other content.
template <typename Insert>
absl::StatusOr<int64_t> EnsureInput(Db& db, const Input& input, const Insert& insert) {
  absl::StatusOr<Stmt> find = db.Prepare(
      absl::StrCat("SELECT id, content_hash FROM ", std::string(input.table), " WHERE name = ?1"));
  if (!find.ok()) return find.status();
  find->Bind(1, input.name);
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (*row) {
    if (find->ColumnText(1) != input.hash) {
      return absl::AlreadyExistsError(
          absl::StrCat("the artifact's ", std::string(input.what), " '", std::string(input.name),
                       "' differs from the ", std::string(input.what),
                       " of that name here (content hash ", input.hash.substr(0, 12), " against ",
                       find->ColumnText(1).substr(0, 12), "); nothing imported"));
    }
    return find->ColumnInt(0);
  }
  absl::Status inserted = insert();
  if (!inserted.ok()) return inserted;
  return db.LastInsertId();
}

// Whether map `map_id` holds, or held, a blob of SHA-256 `sha`: one of its versions records it,
// or its stored blob (of a version recorded before versions kept a hash) hashes to it.
absl::StatusOr<bool> HeldBlob(Db& db, int64_t map_id, std::string_view sha) {
  absl::StatusOr<Stmt> versions =
      db.Prepare("SELECT blob_sha256 FROM map_versions WHERE map_id = ?1 ORDER BY version DESC");
  if (!versions.ok()) return versions.status();
  versions->Bind(1, map_id);
  bool newest = true, newest_unhashed = false;
  while (true) {
    absl::StatusOr<bool> row = versions->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    if (versions->ColumnText(0) == sha) return true;
    if (newest) newest_unhashed = versions->ColumnText(0).empty();
    newest = false;
  }
  if (!newest_unhashed) return false;
  absl::StatusOr<std::string> blob = internal::ReadBlob(db, map_id);
  if (!blob.ok()) return blob.status();
  return Sha256Hex(*blob) == sha;
}

}  // namespace

absl::StatusOr<ImportMapResult> Store::ImportMap(std::string_view name, const MapArtifact& a) {
  const std::string blob_sha = Sha256Hex(a.blob);  // before the lock: maps run to 100s of MB
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  const int64_t now = NowMs();
  const Input surface{"surface", "surfaces", a.surface_name, SurfaceHash(a)};
  absl::StatusOr<int64_t> surface_id = EnsureInput(db_, surface, [&]() -> absl::Status {
    absl::StatusOr<Stmt> ins = db_.Prepare(
        "INSERT INTO surfaces (name, content_hash, json, created_ms) VALUES (?1, ?2, ?3, ?4)");
    if (!ins.ok()) return ins.status();
    ins->Bind(1, surface.name)
        .Bind(2, std::string_view(surface.hash))
        .Bind(3, a.surface_json)
        .Bind(4, now);
    return ins->Run();
  });
  if (!surface_id.ok()) return surface_id.status();
  if (!a.robot_name.empty()) {
    const Input robot{"robot", "robots", a.robot_name, RobotHash(a)};
    absl::StatusOr<int64_t> robot_id = EnsureInput(db_, robot, [&]() -> absl::Status {
      absl::StatusOr<Stmt> ins = db_.Prepare(
          "INSERT INTO robots (name, content_hash, urdf, contacts_json, created_ms) "
          "VALUES (?1, ?2, ?3, ?4, ?5)");
      if (!ins.ok()) return ins.status();
      ins->Bind(1, robot.name)
          .Bind(2, std::string_view(robot.hash))
          .Bind(3, a.robot_urdf)
          .Bind(4, a.robot_contacts_json)
          .Bind(5, now);
      return ins->Run();
    });
    if (!robot_id.ok()) return robot_id.status();
  }
  const std::string key = BuildKey(a.spec, surface.hash, RobotHash(a));
  absl::StatusOr<MapRow> same =
      QueryOneMap("WHERE m.build_key = ?1 AND m.state IN ('building', 'ready')", 0, key);
  if (same.ok()) {
    if (same->state == MapState::kReady) {
      // The same inputs are the same map, or an older version of it, only if it held this
      // blob: a version grown elsewhere, answered "existing", would be lost.
      absl::StatusOr<bool> held = HeldBlob(db_, same->id, blob_sha);
      if (!held.ok()) return held.status();
      if (*held) return ImportMapResult{*std::move(same), true};
      return absl::AlreadyExistsError(absl::StrCat(
          "map '", same->name, "' here has the artifact's inputs but other content (version ",
          same->version,
          " here, none of its versions this blob: grown elsewhere?); delete it "
          "to import this one"));
    }
    return absl::AlreadyExistsError(
        absl::StrCat("map '", same->name, "' with these inputs is building here; import it later"));
  }
  if (!absl::IsNotFound(same.status())) return same.status();
  absl::StatusOr<MapRow> named = QueryOneMap("WHERE m.name = ?1", 0, name);
  if (named.ok()) {
    if (named->state == MapState::kBuilding || named->state == MapState::kReady) {
      return absl::AlreadyExistsError(absl::StrCat(
          "map name '", std::string(name), "' is taken here by a map with other inputs (surface '",
          named->surface_name, "', ", std::string(KindName(named->spec)),
          "); delete it or import with --name"));
    }
    absl::StatusOr<Stmt> drop = db_.Prepare("DELETE FROM maps WHERE id = ?1");
    if (!drop.ok()) return drop.status();
    drop->Bind(1, named->id);
    if (absl::Status st = drop->Run(); !st.ok()) return st;
  } else if (!absl::IsNotFound(named.status())) {
    return named.status();
  }
  absl::StatusOr<Stmt> insert = db_.Prepare(
      "INSERT INTO maps (name, surface_id, kind, params_json, build_key, state, stats_json, "
      "build_seconds, blob_bytes, created_ms, finished_ms) "
      "VALUES (?1, ?2, ?3, ?4, ?5, 'ready', ?6, ?7, ?8, ?9, ?9)");
  if (!insert.ok()) return insert.status();
  insert->Bind(1, name)
      .Bind(2, *surface_id)
      .Bind(3, KindName(a.spec))
      .Bind(4, std::string_view(SpecToJson(a.spec)))
      .Bind(5, std::string_view(key))
      .Bind(6, std::string_view(a.stats_json))
      .Bind(7, a.build_seconds)
      .Bind(8, static_cast<int64_t>(a.blob.size()))
      .Bind(9, now);
  if (absl::Status st = insert->Run(); !st.ok()) return st;
  const int64_t id = db_.LastInsertId();
  if (absl::Status st = internal::InsertBlobChunks(db_, id, a.blob, options_.blob_chunk_bytes);
      !st.ok()) {
    return st;
  }
  if (absl::Status st = internal::InsertVersionRow(db_, id, a.blob,
                                                   {.version = 1,
                                                    .origin = "imported",
                                                    .stats_json = a.stats_json,
                                                    .created_ms = now,
                                                    .blob_sha256 = blob_sha});
      !st.ok()) {
    return st;
  }
  absl::StatusOr<MapRow> created = QueryOneMap("WHERE m.id = ?1", id, "");
  if (!created.ok()) return created.status();
  if (absl::Status st = txn->Commit(); !st.ok()) return st;
  return ImportMapResult{*std::move(created), false};
}

}  // namespace foothold::storage
