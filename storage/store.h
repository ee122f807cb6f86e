// The Foothold database: one SQLite file holding registered inputs and published maps.
//
// Maps are published atomically: BeginBuild inserts a row in state 'building' (no blob);
// PublishMap writes the blob and flips the row to 'ready' in one transaction. A crash before
// that commit leaves only a 'building' row, which the next Open marks failed, so a partial
// map is never visible. A ready map may then gain versions (a recovery map grown by queries):
// PublishVersion swaps its blob for the next version's in one transaction, so a crash leaves
// the version before it, whole. Thread-safe: one connection behind a mutex (footholdd is the only
// writer; WAL lets the sqlite3 shell read alongside).
#ifndef FOOTHOLD_STORAGE_STORE_H_
#define FOOTHOLD_STORAGE_STORE_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "storage/artifact.h"
#include "storage/map_spec.h"
#include "storage/reserve.h"
#include "storage/schema.h"
#include "storage/sqlite.h"

namespace foothold::storage {

struct SurfaceRow {
  int64_t id = 0;
  std::string name;
  std::string content_hash;
  std::string json;
  int64_t created_ms = 0;
};

struct RobotRow {
  int64_t id = 0;
  std::string name;
  std::string content_hash;
  std::string urdf;
  std::string contacts_json;
  int64_t created_ms = 0;
};

struct PutRobotResult {
  RobotRow robot;
  bool created = false;  // false: the identical robot was already there
};

enum class MapState { kBuilding, kReady, kFailed, kCancelled };
std::string_view MapStateName(MapState state);

struct MapRow {
  int64_t id = 0;
  std::string name;
  std::string surface_name;
  std::string surface_hash;
  MapSpec spec;
  std::string build_key;
  MapState state = MapState::kBuilding;
  std::string error;
  std::string stats_json = "{}";
  double build_seconds = 0.0;
  int64_t blob_bytes = 0;
  int64_t created_ms = 0;
  int64_t finished_ms = 0;
  int64_t version = 1;  // the version its blob holds (1 until a growth: PublishVersion)
};

// One published version of a map (map_versions): only the newest one's blob is kept.
struct MapVersionRow {
  int64_t version = 1;
  std::string origin;  // "built", "imported" or "grown"
  std::string note;    // for people: what changed
  int64_t blob_bytes = 0;
  // "" for a version published before versions were recorded, until a growth replaces its
  // blob (PublishVersion records the digest of the blob it replaces).
  std::string blob_sha256;
  std::string stats_json = "{}";
  int64_t vertices_added = 0;
  int64_t edges_added = 0;
  int64_t created_ms = 0;
};

// The next version of a ready map, grown from its newest.
struct GrownVersion {
  int64_t grown_from = 0;  // the version it was grown from
  std::string_view blob;
  std::string_view stats_json = "{}";
  std::string_view note;
  int64_t vertices_added = 0;
  int64_t edges_added = 0;
};

struct PutSurfaceResult {
  SurfaceRow surface;
  bool created = false;  // false: the identical surface was already there
};

struct BeginBuildResult {
  MapRow map;
  bool existing = false;  // true: a live map with the same build key, returned as is
};

struct ImportMapResult {
  MapRow map;
  bool existing = false;  // true: this map (same build key) was already here; nothing written
};

struct StoreOptions {
  std::vector<Migration> migrations = DefaultMigrations();
  std::size_t blob_chunk_bytes = std::size_t{1} << 20;
  int busy_timeout_ms = 5000;
  // Disk space kept in DB-reserve (reserve.h) so that deleting maps and recording the end of
  // a build work on a full disk; 0: none.
  std::size_t reserve_bytes = std::size_t{4} << 20;
};

class Store {
 public:
  // Opens (creating if needed), checks integrity, migrates forward, and marks builds left
  // unfinished by a previous process as failed.
  static absl::StatusOr<std::unique_ptr<Store>> Open(const std::string& path,
                                                     const StoreOptions& options = {});

  // Opens a database this process will never write (store_read_only.cc): SQLite's immutable
  // mode (no locks, no journal, no -wal or -shm files), so many processes may share one file,
  // even on a read-only volume. Refused when it is not at this build's schema version, fails
  // its integrity check, or has a write-ahead log (a writer may still be using it). Every
  // write then fails inside SQLite; footholdd --read-only refuses them before that.
  static absl::StatusOr<std::unique_ptr<Store>> OpenReadOnly(const std::string& path,
                                                             const StoreOptions& options = {});

  int schema_version() const { return schema_version_; }
  // Builds found unfinished (and marked failed) by Open.
  int recovered_builds() const { return recovered_builds_; }

  // Registers a surface by name. The same name with the same content is idempotent; with
  // other content it is AlreadyExists.
  absl::StatusOr<PutSurfaceResult> PutSurface(std::string_view name,
                                              std::string_view canonical_json);
  absl::StatusOr<SurfaceRow> GetSurface(std::string_view name);
  absl::StatusOr<std::vector<SurfaceRow>> ListSurfaces();

  // Registers a robot by name (the caller has parsed it; contacts_json is canonical). Content
  // hash: SHA-256 of urdf + "\n" + contacts_json. Same name, same content: idempotent; other
  // content: AlreadyExists.
  absl::StatusOr<PutRobotResult> PutRobot(std::string_view name, std::string_view urdf,
                                          std::string_view contacts_json);
  absl::StatusOr<RobotRow> GetRobot(std::string_view name);
  absl::StatusOr<std::vector<RobotRow>> ListRobots();

  // Starts a build: the live map with the same build key if there is one, else a new
  // 'building' row (replacing a failed or cancelled map of the same name). AlreadyExists if
  // the name belongs to a live map with another key; NotFound if the surface is unknown.
  absl::StatusOr<BeginBuildResult> BeginBuild(std::string_view name, std::string_view surface_name,
                                              const MapSpec& spec);
  // Writes the blob and flips the map to 'ready', atomically. FailedPrecondition if the map
  // is no longer building (cancelled or deleted meanwhile).
  absl::Status PublishMap(int64_t map_id, std::string_view blob, std::string_view stats_json,
                          double build_seconds);
  // Ends a build without a map (kFailed or kCancelled).
  absl::Status EndBuild(int64_t map_id, MapState state, std::string_view error,
                        double build_seconds);

  // The live (building or ready) map with these inputs; NotFound if there is none.
  absl::StatusOr<MapRow> FindLiveMap(std::string_view surface_name, const MapSpec& spec);
  absl::StatusOr<MapRow> GetMap(std::string_view name);
  absl::StatusOr<MapRow> GetMapById(int64_t map_id);
  absl::StatusOr<std::vector<MapRow>> ListMaps();
  // The published blob of a ready map, and (when `version` is set) the version it holds, read
  // together.
  absl::StatusOr<std::string> ReadMapBlob(int64_t map_id, int64_t* version = nullptr);

  // Publishes the next version of a ready map (store_versions.cc): its blob and statistics
  // replaced and the version recorded in one transaction; the updated row. FailedPrecondition
  // when the map is not ready or no longer at `grown.grown_from` (deleted, rebuilt or grown
  // meanwhile): nothing is written.
  absl::StatusOr<MapRow> PublishVersion(int64_t map_id, const GrownVersion& grown);
  // The versions of a map, oldest first (empty for a map that was never ready).
  absl::StatusOr<std::vector<MapVersionRow>> ListMapVersions(int64_t map_id);
  absl::Status DeleteMap(std::string_view name);

  // Publishes an artifact's map as ready under `name` in one transaction (store_import.cc):
  // registers its surface and robot if absent; AlreadyExists when either name holds other
  // content, or `name` a live map with other inputs, or the live map with the same inputs never
  // held this blob (it grew elsewhere); the live map with the same inputs that holds or held it
  // (an older version of it) is returned as is. The caller has checked that the blob loads.
  absl::StatusOr<ImportMapResult> ImportMap(std::string_view name, const MapArtifact& artifact);

  // PRAGMA integrity_check: "ok" when healthy.
  absl::StatusOr<std::string> IntegrityCheck();
  // Whether the disk-full reserve is in place (false after it was spent and the disk is still
  // full; every delete tries to take it back).
  bool reserve_held();

 private:
  Store(Db db, StoreOptions options) : db_(std::move(db)), options_(std::move(options)) {}
  static absl::StatusOr<std::unique_ptr<Store>> OpenOnce(const std::string& path,
                                                         const StoreOptions& options);
  absl::Status Configure();
  absl::Status Migrate();
  absl::Status RecoverUnfinished();
  absl::Status RecoverUnfinishedOnce();
  absl::StatusOr<MapRow> QueryOneMap(std::string_view where, int64_t id, std::string_view name);
  // The spec's robot content hash ("" for kinds without a robot); NotFound if unregistered.
  absl::StatusOr<std::string> RobotHashLocked(const MapSpec& spec);
  // Runs a small essential write; if the disk is full, spends the reserve and runs it again,
  // then truncates the WAL and takes the reserve back if there is room.
  absl::Status WithReserveLocked(const std::function<absl::Status()>& write);
  void RestoreReserveLocked();

  std::mutex mu_;
  Db db_;
  StoreOptions options_;
  SpaceReserve reserve_;
  int schema_version_ = 0;
  int recovered_builds_ = 0;
};

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_STORE_H_
