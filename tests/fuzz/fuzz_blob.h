// Shared by the map-blob fuzzers: an input whose first byte is even gets its trailing FNV-1a
// checksum made right, so that the fuzzer reaches past the checksum into what the bytes say
// (a blob that passes its checksum but lies, issue 15); and the one surface each fuzzer uses.
#ifndef FOOTHOLD_TESTS_FUZZ_FUZZ_BLOB_H_
#define FOOTHOLD_TESTS_FUZZ_FUZZ_BLOB_H_

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/byte_io.h"
#include "core/geometry/surface_json.h"

namespace foothold::fuzz {

inline std::string BlobFrom(const uint8_t* data, size_t size) {
  std::string blob(reinterpret_cast<const char*>(data), size);
  if (size < 9 || (data[0] & 1) != 0) return blob;
  ByteWriter sum;
  sum.U64(Fnv1a64(std::string_view(blob).substr(0, blob.size() - 8)));
  blob.replace(blob.size() - 8, 8, sum.bytes());
  return blob;
}

// A surface shipped in deploy/surfaces (a fuzzer keeps it in a static: it is read once).
inline geometry::Surface DeploySurface(const std::string& name) {
  std::ifstream in(std::string(FOOTHOLD_DEPLOY_DIR) + "/surfaces/" + name + ".json");
  std::stringstream text;
  text << in.rdbuf();
  return *geometry::ParseSurfaceJson(text.str());
}

}  // namespace foothold::fuzz

#endif  // FOOTHOLD_TESTS_FUZZ_FUZZ_BLOB_H_
