// Storage rows to wire records.
#ifndef FOOTHOLD_SERVER_RECORDS_H_
#define FOOTHOLD_SERVER_RECORDS_H_

#include <vector>

#include "core/geometry/surface.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/registry.pb.h"
#include "storage/store.h"

namespace foothold::server {

v1::MapRecord RecordFromRow(const storage::MapRow& row);
// The map's version history (MapRecord.versions), oldest first.
void VersionsToRecord(const std::vector<storage::MapVersionRow>& versions, v1::MapRecord* out);
// The record, its geometry from `surface` (the row's JSON, parsed).
v1::Surface SurfaceFromRow(const storage::SurfaceRow& row, const geometry::Surface& surface);
// Every loop as the planners see it: clients draw this, they need not parse the JSON.
void GeometryToProto(const geometry::Surface& surface, v1::SurfaceGeometry* out);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RECORDS_H_
