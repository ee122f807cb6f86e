#include "server/records.h"

#include "server/map_kinds.h"

namespace foothold::server {

v1::MapRecord RecordFromRow(const storage::MapRow& row) {
  v1::MapRecord r;
  r.set_name(row.name);
  r.set_id(row.id);
  switch (row.state) {
    case storage::MapState::kBuilding:
      r.set_state(v1::MAP_STATE_BUILDING);
      break;
    case storage::MapState::kReady:
      r.set_state(v1::MAP_STATE_READY);
      r.set_progress(1.0);
      break;
    case storage::MapState::kFailed:
      r.set_state(v1::MAP_STATE_FAILED);
      break;
    case storage::MapState::kCancelled:
      r.set_state(v1::MAP_STATE_CANCELLED);
      break;
  }
  r.set_surface(row.surface_name);
  r.set_surface_hash(row.surface_hash);
  SpecToProto(row.spec, r.mutable_spec());
  r.set_build_seconds(row.build_seconds);
  r.set_blob_bytes(row.blob_bytes);
  r.set_error(row.error);
  r.set_created_unix_ms(row.created_ms);
  if (row.state == storage::MapState::kReady) {
    r.set_ready_unix_ms(row.finished_ms);
    StatsToRecord(row.spec, row.stats_json, &r);
  }
  return r;
}

v1::Surface SurfaceFromRow(const storage::SurfaceRow& row, const geometry::Surface& surface) {
  v1::Surface s;
  s.set_name(row.name);
  s.set_content_hash(row.content_hash);
  s.set_json(row.json);
  s.set_num_loops(surface.num_loops());
  s.set_total_length(surface.total_length());
  s.set_created_unix_ms(row.created_ms);
  return s;
}

}  // namespace foothold::server
