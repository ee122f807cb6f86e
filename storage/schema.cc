#include "storage/schema.h"

namespace foothold::storage {

const std::vector<Migration>& DefaultMigrations() {
  static const std::vector<Migration>* migrations = new std::vector<Migration>{
      {"surfaces, maps and chunked map blobs",
       R"sql(
CREATE TABLE surfaces (
  id           INTEGER PRIMARY KEY,
  name         TEXT NOT NULL UNIQUE,
  content_hash TEXT NOT NULL,   -- SHA-256 of the canonical JSON
  json         TEXT NOT NULL,   -- canonical JSON (geometry::SurfaceToJson)
  created_ms   INTEGER NOT NULL
);
CREATE TABLE maps (
  -- AUTOINCREMENT: a map id is never reused, so caches keyed by id cannot go stale.
  id            INTEGER PRIMARY KEY AUTOINCREMENT,
  name          TEXT NOT NULL UNIQUE,
  surface_id    INTEGER NOT NULL REFERENCES surfaces(id),
  kind          TEXT NOT NULL,
  params_json   TEXT NOT NULL,
  build_key     TEXT NOT NULL,
  state         TEXT NOT NULL CHECK (state IN ('building', 'ready', 'failed', 'cancelled')),
  error         TEXT NOT NULL DEFAULT '',
  stats_json    TEXT NOT NULL DEFAULT '{}',
  build_seconds REAL NOT NULL DEFAULT 0,
  blob_bytes    INTEGER NOT NULL DEFAULT 0,
  created_ms    INTEGER NOT NULL,
  finished_ms   INTEGER NOT NULL DEFAULT 0
);
-- One live (building or ready) map per build key; failed attempts may pile up until reused.
CREATE UNIQUE INDEX maps_live_key ON maps(build_key) WHERE state IN ('building', 'ready');
-- A map's serialised form in chunks (a tile per row for tiled kinds). Written only inside
-- the transaction that flips the map to 'ready'.
CREATE TABLE map_blobs (
  map_id INTEGER NOT NULL REFERENCES maps(id) ON DELETE CASCADE,
  seq    INTEGER NOT NULL,
  data   BLOB NOT NULL,
  PRIMARY KEY (map_id, seq)
);
)sql"},
      {"robots (URDF + contact sidecar)",
       R"sql(
CREATE TABLE robots (
  id            INTEGER PRIMARY KEY,
  name          TEXT NOT NULL UNIQUE,
  content_hash  TEXT NOT NULL,   -- SHA-256 of urdf, a newline, contacts_json
  urdf          TEXT NOT NULL,   -- as given
  contacts_json TEXT NOT NULL,   -- canonical sidecar JSON (sorted keys)
  created_ms    INTEGER NOT NULL
);
)sql"},
      {"map versions (recovery maps grown by queries)",
       R"sql(
-- The version the map's blob holds now; a growth publishes the next one (store_versions.cc).
ALTER TABLE maps ADD COLUMN version INTEGER NOT NULL DEFAULT 1;
-- A ready map's history, a row per published version. Only the newest version's blob is kept
-- (map_blobs); its size and SHA-256 are recorded for every version.
CREATE TABLE map_versions (
  map_id         INTEGER NOT NULL REFERENCES maps(id) ON DELETE CASCADE,
  version        INTEGER NOT NULL,
  origin         TEXT NOT NULL CHECK (origin IN ('built', 'imported', 'grown')),
  note           TEXT NOT NULL DEFAULT '',
  blob_bytes     INTEGER NOT NULL,
  blob_sha256    TEXT NOT NULL,   -- '' for versions published before this migration
  stats_json     TEXT NOT NULL DEFAULT '{}',
  vertices_added INTEGER NOT NULL DEFAULT 0,
  edges_added    INTEGER NOT NULL DEFAULT 0,
  created_ms     INTEGER NOT NULL,
  PRIMARY KEY (map_id, version)
);
INSERT INTO map_versions (map_id, version, origin, blob_bytes, blob_sha256, stats_json,
                          created_ms)
  SELECT id, 1, 'built', blob_bytes, '', stats_json, finished_ms FROM maps
  WHERE state = 'ready';
)sql"},
  };
  return *migrations;
}

}  // namespace foothold::storage
