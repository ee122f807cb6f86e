// Storage rows to wire records.
#ifndef FOOTHOLD_SERVER_RECORDS_H_
#define FOOTHOLD_SERVER_RECORDS_H_

#include "core/geometry/surface.h"
#include "foothold/v1/maps.pb.h"
#include "foothold/v1/registry.pb.h"
#include "storage/store.h"

namespace foothold::server {

v1::MapRecord RecordFromRow(const storage::MapRow& row);
v1::Surface SurfaceFromRow(const storage::SurfaceRow& row, const geometry::Surface& surface);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_RECORDS_H_
