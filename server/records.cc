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
  r.set_version(row.version);
  if (row.state == storage::MapState::kReady) {
    r.set_ready_unix_ms(row.finished_ms);
    StatsToRecord(row.spec, row.stats_json, &r);
  }
  return r;
}

void VersionsToRecord(const std::vector<storage::MapVersionRow>& versions, v1::MapRecord* out) {
  for (const storage::MapVersionRow& row : versions) {
    v1::MapVersion* v = out->add_versions();
    v->set_version(row.version);
    v->set_origin(row.origin);
    v->set_note(row.note);
    v->set_blob_bytes(row.blob_bytes);
    v->set_blob_sha256(row.blob_sha256);
    v->set_vertices_added(static_cast<int32_t>(row.vertices_added));
    v->set_edges_added(static_cast<int32_t>(row.edges_added));
    v->set_created_unix_ms(row.created_ms);
  }
}

void GeometryToProto(const geometry::Surface& surface, v1::SurfaceGeometry* out) {
  auto points = [](const std::vector<geometry::Vec2>& vertices, v1::Polyline* line) {
    for (const geometry::Vec2& v : vertices) {
      v1::Vec2* p = line->add_points();
      p->set_x(v.x());
      p->set_y(v.y());
    }
  };
  for (const geometry::Loop& loop : surface.loops()) {
    v1::SurfaceLoop* l = out->add_loops();
    switch (loop.shape) {
      case geometry::LoopShape::kPolygon:
        points(loop.vertices, l->mutable_polygon());
        break;
      case geometry::LoopShape::kProfile:
        points(loop.vertices, l->mutable_profile());
        break;
      case geometry::LoopShape::kCircle:
        l->mutable_circle()->mutable_center()->set_x(loop.center.x());
        l->mutable_circle()->mutable_center()->set_y(loop.center.y());
        l->mutable_circle()->set_radius(loop.radius);
        break;
    }
    l->set_free_inside(loop.free_inside);
    l->set_friction(loop.friction);
    l->set_theta_max_deg(loop.theta_max_deg);
  }
}

v1::Surface SurfaceFromRow(const storage::SurfaceRow& row, const geometry::Surface& surface) {
  v1::Surface s;
  s.set_name(row.name);
  s.set_content_hash(row.content_hash);
  s.set_json(row.json);
  s.set_num_loops(surface.num_loops());
  s.set_total_length(surface.total_length());
  s.set_created_unix_ms(row.created_ms);
  GeometryToProto(surface, s.mutable_geometry());
  return s;
}

}  // namespace foothold::server
