#include "storage/store.h"

#include <algorithm>
#include <functional>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "storage/clock.h"
#include "storage/map_rows.h"
#include "storage/sha256.h"
#include "text/quote.h"

namespace foothold::storage {
namespace {

absl::StatusOr<MapState> ParseState(std::string_view text) {
  if (text == "building") return MapState::kBuilding;
  if (text == "ready") return MapState::kReady;
  if (text == "failed") return MapState::kFailed;
  if (text == "cancelled") return MapState::kCancelled;
  return absl::DataLossError(absl::StrCat("unknown stored map state ", QuoteText(text), ""));
}

constexpr std::string_view kMapColumns =
    "m.id, m.name, s.name, s.content_hash, m.kind, m.params_json, m.build_key, m.state, "
    "m.error, m.stats_json, m.build_seconds, m.blob_bytes, m.created_ms, m.finished_ms, "
    "m.version "
    "FROM maps m JOIN surfaces s ON s.id = m.surface_id ";

absl::StatusOr<MapRow> ReadMapRow(const Stmt& st) {
  MapRow row;
  row.id = st.ColumnInt(0);
  row.name = st.ColumnText(1);
  row.surface_name = st.ColumnText(2);
  row.surface_hash = st.ColumnText(3);
  absl::StatusOr<MapSpec> spec = SpecFromJson(st.ColumnText(4), st.ColumnText(5));
  if (!spec.ok()) return spec.status();
  row.spec = *spec;
  row.build_key = st.ColumnText(6);
  absl::StatusOr<MapState> state = ParseState(st.ColumnText(7));
  if (!state.ok()) return state.status();
  row.state = *state;
  row.error = st.ColumnText(8);
  row.stats_json = st.ColumnText(9);
  row.build_seconds = st.ColumnDouble(10);
  row.blob_bytes = st.ColumnInt(11);
  row.created_ms = st.ColumnInt(12);
  row.finished_ms = st.ColumnInt(13);
  row.version = st.ColumnInt(14);
  return row;
}

SurfaceRow ReadSurfaceRow(const Stmt& st) {
  return SurfaceRow{st.ColumnInt(0), st.ColumnText(1), st.ColumnText(2), st.ColumnText(3),
                    st.ColumnInt(4)};
}

RobotRow ReadRobotRow(const Stmt& st) {
  return RobotRow{st.ColumnInt(0),  st.ColumnText(1), st.ColumnText(2),
                  st.ColumnText(3), st.ColumnText(4), st.ColumnInt(5)};
}

constexpr std::string_view kRobotColumns =
    "SELECT id, name, content_hash, urdf, contacts_json, created_ms FROM robots ";

constexpr std::string_view kSurfaceColumns =
    "SELECT id, name, content_hash, json, created_ms FROM surfaces ";

#define FH_RETURN_IF_ERROR(expr) \
  do {                           \
    absl::Status _st = (expr);   \
    if (!_st.ok()) return _st;   \
  } while (0)

// A registered input (surface, robot): how to find it by name and how to add it.
template <typename Row>
struct NamedTable {
  std::string_view what;     // "surface", "robot": for messages
  std::string_view columns;  // "SELECT ... FROM table " in ReadRow's order
  Row (*read)(const Stmt&);
  // Inserts the row (name and hash given) and returns it with its id.
  std::function<absl::StatusOr<Row>(std::string_view name, const std::string& hash)> insert;
};

// The one name-keyed put of both: in one transaction, the row of that name when its content
// hash is `hash` (created = false); ALREADY_EXISTS when other content holds the name; else the
// new row (created = true).
template <typename Row>
absl::StatusOr<std::pair<Row, bool>> PutByName(Db& db, const NamedTable<Row>& table,
                                               std::string_view name, const std::string& hash) {
  absl::StatusOr<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<Stmt> find =
      db.Prepare(absl::StrCat(std::string(table.columns), "WHERE name = ?1"));
  if (!find.ok()) return find.status();
  find->Bind(1, name);
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (*row) {
    Row existing = table.read(*find);
    if (existing.content_hash != hash) {
      return absl::AlreadyExistsError(absl::StrCat(
          std::string(table.what), " name ", QuoteText(name), " is taken by a different ",
          std::string(table.what), " (content hash ", existing.content_hash.substr(0, 12),
          ", this one ", hash.substr(0, 12), ")"));
    }
    return std::pair{std::move(existing), false};
  }
  absl::StatusOr<Row> created = table.insert(name, hash);
  if (!created.ok()) return created.status();
  FH_RETURN_IF_ERROR(txn->Commit());
  return std::pair{*std::move(created), true};
}

}  // namespace

std::string_view MapStateName(MapState state) {
  switch (state) {
    case MapState::kBuilding:
      return "building";
    case MapState::kReady:
      return "ready";
    case MapState::kFailed:
      return "failed";
    case MapState::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

absl::StatusOr<std::unique_ptr<Store>> Store::Open(const std::string& path,
                                                   const StoreOptions& options) {
  absl::StatusOr<std::unique_ptr<Store>> store = OpenOnce(path, options);
  if (store.ok() || path == ":memory:" || path.empty()) return store;
  // Opening writes too (the WAL index, recovering unfinished builds): on a full disk it may
  // need the reserve. Spent, it is taken back by the first delete that frees room.
  if (!SpaceReserve(path + "-reserve", options.reserve_bytes).Release()) return store;
  StoreOptions again = options;
  again.reserve_bytes = 0;
  absl::StatusOr<std::unique_ptr<Store>> retried = OpenOnce(path, again);
  if (retried.ok()) (*retried)->reserve_ = SpaceReserve(path + "-reserve", options.reserve_bytes);
  return retried.ok() ? std::move(retried) : std::move(store);
}

absl::StatusOr<std::unique_ptr<Store>> Store::OpenOnce(const std::string& path,
                                                       const StoreOptions& options) {
  absl::StatusOr<Db> db = Db::Open(path);
  if (!db.ok()) return db.status();
  std::unique_ptr<Store> store(new Store(std::move(*db), options));
  std::lock_guard<std::mutex> lock(store->mu_);
  if (path != ":memory:" && !path.empty()) {
    store->reserve_ = SpaceReserve(path + "-reserve", options.reserve_bytes);
    (void)store->reserve_.Ensure();  // a full disk at start: reserve_held() says so
  }
  FH_RETURN_IF_ERROR(store->Configure());
  FH_RETURN_IF_ERROR(store->Migrate());
  FH_RETURN_IF_ERROR(store->RecoverUnfinished());
  return store;
}

absl::Status Store::Configure() {
  // busy_timeout first, so that a concurrent reader does not fail the pragmas below.
  FH_RETURN_IF_ERROR(db_.Exec(absl::StrCat("PRAGMA busy_timeout = ", options_.busy_timeout_ms)));
  absl::StatusOr<std::string> mode = db_.QueryText("PRAGMA journal_mode = WAL");
  if (!mode.ok()) return mode.status();
  if (*mode != "wal") {
    return absl::FailedPreconditionError(
        absl::StrCat("database refuses WAL journal mode (got '", *mode, "')"));
  }
  // NORMAL is crash-safe in WAL mode (a power cut may lose the last commits, never
  // consistency).
  FH_RETURN_IF_ERROR(db_.Exec("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON"));
  // Debian builds SQLite with SECURE_DELETE on: deleting a map would overwrite every page of
  // its blob with zeros, through the WAL, so freeing 5 MB needed 5 MB of free disk first.
  // Map blobs are not secrets; freed pages only go on the freelist.
  FH_RETURN_IF_ERROR(db_.Exec("PRAGMA secure_delete = OFF"));
  absl::StatusOr<std::string> integrity = db_.QueryText("PRAGMA integrity_check");
  if (!integrity.ok()) return integrity.status();
  if (*integrity != "ok") {
    return absl::DataLossError(absl::StrCat("database integrity check failed: ", *integrity));
  }
  return absl::OkStatus();
}

absl::Status Store::Migrate() {
  absl::StatusOr<std::string> text = db_.QueryText("PRAGMA user_version");
  if (!text.ok()) return text.status();
  int version = 0;
  if (!absl::SimpleAtoi(*text, &version)) return absl::DataLossError("unreadable user_version");
  const int latest = static_cast<int>(options_.migrations.size());
  if (version > latest) {
    return absl::FailedPreconditionError(absl::StrCat("database schema version ", version,
                                                      " is newer than this build supports (",
                                                      latest, "); upgrade footholdd"));
  }
  for (int v = version; v < latest; ++v) {
    absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
    if (!txn.ok()) return txn.status();
    absl::Status status = db_.Exec(options_.migrations[v].sql);
    if (!status.ok()) {
      return absl::Status(
          status.code(), absl::StrCat("migration ", v + 1, " (", options_.migrations[v].description,
                                      ") failed: ", status.message()));
    }
    // A pragma takes no bound parameters; the value is an integer we produced.
    FH_RETURN_IF_ERROR(db_.Exec(absl::StrCat("PRAGMA user_version = ", v + 1)));
    FH_RETURN_IF_ERROR(txn->Commit());
  }
  schema_version_ = latest;
  return absl::OkStatus();
}

absl::Status Store::WithReserveLocked(const std::function<absl::Status()>& write) {
  absl::Status status = write();
  if (absl::IsResourceExhausted(status) && reserve_.Release()) {
    status = write();
    RestoreReserveLocked();
  }
  return status;
}

void Store::RestoreReserveLocked() {
  if (reserve_.path().empty()) return;
  // The WAL grew into the freed space; moved into the database (whose freed pages it reuses)
  // and truncated, it gives the space back.
  (void)db_.Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  (void)reserve_.Ensure();
}

bool Store::reserve_held() {
  std::lock_guard<std::mutex> lock(mu_);
  return reserve_.held();
}

absl::Status Store::RecoverUnfinished() {
  return WithReserveLocked([this] { return RecoverUnfinishedOnce(); });
}

absl::Status Store::RecoverUnfinishedOnce() {
  absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<Stmt> mark = db_.Prepare(
      "UPDATE maps SET state = 'failed', error = ?1, finished_ms = ?2 WHERE state = 'building'");
  if (!mark.ok()) return mark.status();
  mark->Bind(1, std::string_view("interrupted: footholdd stopped before the build finished"))
      .Bind(2, NowMs());
  FH_RETURN_IF_ERROR(mark->Run());
  recovered_builds_ = db_.Changes();
  // Belt and braces: only ready maps may own blob rows.
  absl::StatusOr<Stmt> orphans = db_.Prepare(
      "DELETE FROM map_blobs WHERE map_id NOT IN (SELECT id FROM maps WHERE state = 'ready')");
  if (!orphans.ok()) return orphans.status();
  FH_RETURN_IF_ERROR(orphans->Run());
  return txn->Commit();
}

absl::StatusOr<PutSurfaceResult> Store::PutSurface(std::string_view name,
                                                   std::string_view canonical_json) {
  std::lock_guard<std::mutex> lock(mu_);
  const NamedTable<SurfaceRow> table{
      "surface", kSurfaceColumns, ReadSurfaceRow,
      [&](std::string_view n, const std::string& hash) -> absl::StatusOr<SurfaceRow> {
        absl::StatusOr<Stmt> insert = db_.Prepare(
            "INSERT INTO surfaces (name, content_hash, json, created_ms) VALUES (?1, ?2, ?3, ?4)");
        if (!insert.ok()) return insert.status();
        const int64_t now = NowMs();
        insert->Bind(1, n).Bind(2, std::string_view(hash)).Bind(3, canonical_json).Bind(4, now);
        FH_RETURN_IF_ERROR(insert->Run());
        return SurfaceRow{db_.LastInsertId(), std::string(n), hash, std::string(canonical_json),
                          now};
      }};
  absl::StatusOr<std::pair<SurfaceRow, bool>> put =
      PutByName(db_, table, name, Sha256Hex(canonical_json));
  if (!put.ok()) return put.status();
  return PutSurfaceResult{std::move(put->first), put->second};
}

absl::StatusOr<SurfaceRow> Store::GetSurface(std::string_view name) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> find =
      db_.Prepare(absl::StrCat(std::string(kSurfaceColumns), "WHERE name = ?1"));
  if (!find.ok()) return find.status();
  find->Bind(1, name);
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return absl::NotFoundError(absl::StrCat("surface ", QuoteText(name), " is not registered"));
  return ReadSurfaceRow(*find);
}

absl::StatusOr<std::vector<SurfaceRow>> Store::ListSurfaces() {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> list =
      db_.Prepare(absl::StrCat(std::string(kSurfaceColumns), "ORDER BY name"));
  if (!list.ok()) return list.status();
  std::vector<SurfaceRow> out;
  while (true) {
    absl::StatusOr<bool> row = list->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    out.push_back(ReadSurfaceRow(*list));
  }
  return out;
}

absl::StatusOr<PutRobotResult> Store::PutRobot(std::string_view name, std::string_view urdf,
                                               std::string_view contacts_json) {
  std::lock_guard<std::mutex> lock(mu_);
  const NamedTable<RobotRow> table{
      "robot", kRobotColumns, ReadRobotRow,
      [&](std::string_view n, const std::string& hash) -> absl::StatusOr<RobotRow> {
        absl::StatusOr<Stmt> insert = db_.Prepare(
            "INSERT INTO robots (name, content_hash, urdf, contacts_json, created_ms) "
            "VALUES (?1, ?2, ?3, ?4, ?5)");
        if (!insert.ok()) return insert.status();
        const int64_t now = NowMs();
        insert->Bind(1, n)
            .Bind(2, std::string_view(hash))
            .Bind(3, urdf)
            .Bind(4, contacts_json)
            .Bind(5, now);
        FH_RETURN_IF_ERROR(insert->Run());
        return RobotRow{db_.LastInsertId(),
                        std::string(n),
                        hash,
                        std::string(urdf),
                        std::string(contacts_json),
                        now};
      }};
  absl::StatusOr<std::pair<RobotRow, bool>> put =
      PutByName(db_, table, name,
                Sha256Hex(absl::StrCat(std::string(urdf), "\n", std::string(contacts_json))));
  if (!put.ok()) return put.status();
  return PutRobotResult{std::move(put->first), put->second};
}

absl::StatusOr<RobotRow> Store::GetRobot(std::string_view name) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> find =
      db_.Prepare(absl::StrCat(std::string(kRobotColumns), "WHERE name = ?1"));
  if (!find.ok()) return find.status();
  find->Bind(1, name);
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return absl::NotFoundError(absl::StrCat("robot ", QuoteText(name), " is not registered"));
  return ReadRobotRow(*find);
}

absl::StatusOr<std::vector<RobotRow>> Store::ListRobots() {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> list =
      db_.Prepare(absl::StrCat(std::string(kRobotColumns), "ORDER BY name"));
  if (!list.ok()) return list.status();
  std::vector<RobotRow> out;
  while (true) {
    absl::StatusOr<bool> row = list->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    out.push_back(ReadRobotRow(*list));
  }
  return out;
}

absl::StatusOr<std::string> Store::RobotHashLocked(const MapSpec& spec) {
  const std::string robot = RobotOf(spec);
  if (robot.empty()) return std::string();
  absl::StatusOr<Stmt> find = db_.Prepare("SELECT content_hash FROM robots WHERE name = ?1");
  if (!find.ok()) return find.status();
  find->Bind(1, std::string_view(robot));
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return absl::NotFoundError(absl::StrCat("robot ", QuoteText(robot), " is not registered"));
  return find->ColumnText(0);
}

absl::StatusOr<MapRow> Store::QueryOneMap(std::string_view where, int64_t id,
                                          std::string_view name) {
  absl::StatusOr<Stmt> find =
      db_.Prepare(absl::StrCat("SELECT ", std::string(kMapColumns), std::string(where)));
  if (!find.ok()) return find.status();
  if (name.empty()) {
    find->Bind(1, id);
  } else {
    find->Bind(1, name);
  }
  absl::StatusOr<bool> row = find->Step();
  if (!row.ok()) return row.status();
  if (!*row) {
    return absl::NotFoundError(name.empty()
                                   ? absl::StrCat("map id ", id, " does not exist")
                                   : absl::StrCat("map ", QuoteText(name), " does not exist"));
  }
  return ReadMapRow(*find);
}

absl::StatusOr<BeginBuildResult> Store::BeginBuild(std::string_view name,
                                                   std::string_view surface_name,
                                                   const MapSpec& spec) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();

  absl::StatusOr<Stmt> surface =
      db_.Prepare("SELECT id, content_hash FROM surfaces WHERE name = ?1");
  if (!surface.ok()) return surface.status();
  surface->Bind(1, surface_name);
  absl::StatusOr<bool> found = surface->Step();
  if (!found.ok()) return found.status();
  if (!*found) {
    return absl::NotFoundError(
        absl::StrCat("surface ", QuoteText(surface_name), " is not registered"));
  }
  const int64_t surface_id = surface->ColumnInt(0);
  absl::StatusOr<std::string> robot_hash = RobotHashLocked(spec);
  if (!robot_hash.ok()) return robot_hash.status();
  const std::string key = BuildKey(spec, surface->ColumnText(1), *robot_hash);

  // Same inputs, live map: that map is the answer, whatever it is called.
  absl::StatusOr<MapRow> same =
      QueryOneMap("WHERE m.build_key = ?1 AND m.state IN ('building', 'ready')", 0, key);
  if (same.ok()) return BeginBuildResult{*std::move(same), true};
  if (!absl::IsNotFound(same.status())) return same.status();

  absl::StatusOr<MapRow> named = QueryOneMap("WHERE m.name = ?1", 0, name);
  if (named.ok()) {
    if (named->state == MapState::kBuilding || named->state == MapState::kReady) {
      return absl::AlreadyExistsError(absl::StrCat(
          "map name ", QuoteText(name), " is taken by a map with other inputs (surface '",
          named->surface_name, "', ", std::string(KindName(named->spec)), " ",
          SpecToJson(named->spec), "); delete it first or pick another name"));
    }
    absl::StatusOr<Stmt> drop = db_.Prepare("DELETE FROM maps WHERE id = ?1");
    if (!drop.ok()) return drop.status();
    drop->Bind(1, named->id);
    FH_RETURN_IF_ERROR(drop->Run());
  } else if (!absl::IsNotFound(named.status())) {
    return named.status();
  }

  absl::StatusOr<Stmt> insert = db_.Prepare(
      "INSERT INTO maps (name, surface_id, kind, params_json, build_key, state, created_ms) "
      "VALUES (?1, ?2, ?3, ?4, ?5, 'building', ?6)");
  if (!insert.ok()) return insert.status();
  insert->Bind(1, name)
      .Bind(2, surface_id)
      .Bind(3, KindName(spec))
      .Bind(4, std::string_view(SpecToJson(spec)))
      .Bind(5, std::string_view(key))
      .Bind(6, NowMs());
  FH_RETURN_IF_ERROR(insert->Run());
  absl::StatusOr<MapRow> created = QueryOneMap("WHERE m.id = ?1", db_.LastInsertId(), "");
  if (!created.ok()) return created.status();
  FH_RETURN_IF_ERROR(txn->Commit());
  return BeginBuildResult{*std::move(created), false};
}

absl::Status Store::PublishMap(int64_t map_id, std::string_view blob, std::string_view stats_json,
                               double build_seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  absl::StatusOr<Stmt> state = db_.Prepare("SELECT state FROM maps WHERE id = ?1");
  if (!state.ok()) return state.status();
  state->Bind(1, map_id);
  absl::StatusOr<bool> row = state->Step();
  if (!row.ok()) return row.status();
  if (!*row || state->ColumnText(0) != "building") {
    return absl::FailedPreconditionError(
        absl::StrCat("map id ", map_id, " is no longer building; not published"));
  }
  FH_RETURN_IF_ERROR(internal::InsertBlobChunks(db_, map_id, blob, options_.blob_chunk_bytes));
  absl::StatusOr<Stmt> flip = db_.Prepare(
      "UPDATE maps SET state = 'ready', stats_json = ?2, build_seconds = ?3, blob_bytes = ?4, "
      "finished_ms = ?5, error = '' WHERE id = ?1 AND state = 'building'");
  if (!flip.ok()) return flip.status();
  flip->Bind(1, map_id)
      .Bind(2, stats_json)
      .Bind(3, build_seconds)
      .Bind(4, static_cast<int64_t>(blob.size()))
      .Bind(5, NowMs());
  FH_RETURN_IF_ERROR(flip->Run());
  if (db_.Changes() != 1) {
    // The transaction rolls back: no blob rows survive for a map that is not building.
    return absl::FailedPreconditionError(
        absl::StrCat("map id ", map_id, " is no longer building; not published"));
  }
  FH_RETURN_IF_ERROR(internal::InsertVersionRow(
      db_, map_id, blob,
      {.version = 1, .origin = "built", .stats_json = stats_json, .created_ms = NowMs()}));
  return txn->Commit();
}

absl::Status Store::EndBuild(int64_t map_id, MapState state, std::string_view error,
                             double build_seconds) {
  if (state != MapState::kFailed && state != MapState::kCancelled) {
    return absl::InvalidArgumentError("EndBuild takes kFailed or kCancelled");
  }
  std::lock_guard<std::mutex> lock(mu_);
  return WithReserveLocked([&]() -> absl::Status {
    absl::StatusOr<Stmt> end = db_.Prepare(
        "UPDATE maps SET state = ?2, error = ?3, build_seconds = ?4, finished_ms = ?5 "
        "WHERE id = ?1 AND state = 'building'");
    if (!end.ok()) return end.status();
    end->Bind(1, map_id)
        .Bind(2, MapStateName(state))
        .Bind(3, error)
        .Bind(4, build_seconds)
        .Bind(5, NowMs());
    return end->Run();
  });
}

absl::StatusOr<MapRow> Store::FindLiveMap(std::string_view surface_name, const MapSpec& spec) {
  absl::StatusOr<SurfaceRow> surface = GetSurface(surface_name);
  if (!surface.ok()) return surface.status();
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<std::string> robot_hash = RobotHashLocked(spec);
  if (!robot_hash.ok()) return robot_hash.status();
  return QueryOneMap("WHERE m.build_key = ?1 AND m.state IN ('building', 'ready')", 0,
                     BuildKey(spec, surface->content_hash, *robot_hash));
}

absl::StatusOr<MapRow> Store::GetMap(std::string_view name) {
  std::lock_guard<std::mutex> lock(mu_);
  return QueryOneMap("WHERE m.name = ?1", 0, name);
}

absl::StatusOr<MapRow> Store::GetMapById(int64_t map_id) {
  std::lock_guard<std::mutex> lock(mu_);
  return QueryOneMap("WHERE m.id = ?1", map_id, "");
}

absl::StatusOr<std::vector<MapRow>> Store::ListMaps() {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> list =
      db_.Prepare(absl::StrCat("SELECT ", std::string(kMapColumns), "ORDER BY m.name"));
  if (!list.ok()) return list.status();
  std::vector<MapRow> out;
  while (true) {
    absl::StatusOr<bool> row = list->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    absl::StatusOr<MapRow> map = ReadMapRow(*list);
    if (!map.ok()) return map.status();
    out.push_back(*std::move(map));
  }
  return out;
}

absl::StatusOr<std::string> Store::ReadMapBlob(int64_t map_id, int64_t* version) {
  std::lock_guard<std::mutex> lock(mu_);
  absl::StatusOr<Stmt> state =
      db_.Prepare("SELECT state, blob_bytes, version FROM maps WHERE id = ?1");
  if (!state.ok()) return state.status();
  state->Bind(1, map_id);
  absl::StatusOr<bool> row = state->Step();
  if (!row.ok()) return row.status();
  if (!*row) return absl::NotFoundError(absl::StrCat("map id ", map_id, " does not exist"));
  if (state->ColumnText(0) != "ready") {
    return absl::FailedPreconditionError(
        absl::StrCat("map id ", map_id, " is ", state->ColumnText(0), ", not ready"));
  }
  const int64_t expected = state->ColumnInt(1);
  if (version != nullptr) *version = state->ColumnInt(2);
  absl::StatusOr<std::string> blob =
      internal::ReadBlob(db_, map_id, static_cast<std::size_t>(std::max<int64_t>(0, expected)));
  if (!blob.ok()) return blob.status();
  if (static_cast<int64_t>(blob->size()) != expected) {
    return absl::DataLossError(
        absl::StrCat("map id ", map_id, " blob has ", blob->size(), " bytes, expected ", expected));
  }
  return blob;
}

absl::Status Store::DeleteMap(std::string_view name) {
  std::lock_guard<std::mutex> lock(mu_);
  int changes = 0;
  FH_RETURN_IF_ERROR(WithReserveLocked([&]() -> absl::Status {
    absl::StatusOr<Stmt> drop = db_.Prepare("DELETE FROM maps WHERE name = ?1");
    if (!drop.ok()) return drop.status();
    drop->Bind(1, name);
    FH_RETURN_IF_ERROR(drop->Run());
    changes = db_.Changes();
    return absl::OkStatus();
  }));
  if (changes == 0)
    return absl::NotFoundError(absl::StrCat("map ", QuoteText(name), " does not exist"));
  RestoreReserveLocked();  // a reserve spent earlier comes back once deletes free room
  return absl::OkStatus();
}

absl::StatusOr<std::string> Store::IntegrityCheck() {
  std::lock_guard<std::mutex> lock(mu_);
  return db_.QueryText("PRAGMA integrity_check");
}

}  // namespace foothold::storage
