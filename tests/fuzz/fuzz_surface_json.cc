// libFuzzer: the surface JSON (core/geometry/surface_json.h). A document parses or is refused
// with a message; a parsed surface writes canonical JSON that parses to the same JSON.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/geometry/surface_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<foothold::geometry::Surface> surface = foothold::geometry::ParseSurfaceJson(text);
  if (!surface.ok()) {
    if (surface.status().message().empty()) std::abort();  // a refusal always says why
    return 0;
  }
  const std::string canonical = foothold::geometry::SurfaceToJson(*surface);
  absl::StatusOr<foothold::geometry::Surface> again =
      foothold::geometry::ParseSurfaceJson(canonical);
  if (!again.ok() || foothold::geometry::SurfaceToJson(*again) != canonical) std::abort();
  return 0;
}
