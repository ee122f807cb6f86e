// SHA-256 content hashes: of registered inputs, of map blobs and of artifacts. OpenSSL's, in
// one place, so every hash the store keeps or compares is computed the same way.
#ifndef FOOTHOLD_STORAGE_SHA256_H_
#define FOOTHOLD_STORAGE_SHA256_H_

#include <string>
#include <string_view>

namespace foothold::storage {

// Lower-case hex digest of `data` (64 characters).
std::string Sha256Hex(std::string_view data);

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_SHA256_H_
