// SHA-256 (FIPS 180-4), for content hashes of registered inputs. Small enough to own rather
// than pull a crypto library into storage/.
#ifndef FOOTHOLD_STORAGE_SHA256_H_
#define FOOTHOLD_STORAGE_SHA256_H_

#include <string>
#include <string_view>

namespace foothold::storage {

// Lower-case hex digest of `data` (64 characters).
std::string Sha256Hex(std::string_view data);

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_SHA256_H_
