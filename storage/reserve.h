// Disk space held back so that freeing space stays possible on a full disk. SQLite needs to
// write even to delete (WAL frames, freelist pages), so once the filesystem was full `maps
// delete` failed too ("database or disk is full", issue 15). The store keeps a file of real,
// allocated bytes next to the database; when an essential small write (a delete, recording
// the end of a build) finds the disk full, it releases the file, retries, truncates the WAL
// and takes the space back if it can.
#ifndef FOOTHOLD_STORAGE_RESERVE_H_
#define FOOTHOLD_STORAGE_RESERVE_H_

#include <cstddef>
#include <string>

#include "absl/status/status.h"

namespace foothold::storage {

class SpaceReserve {
 public:
  SpaceReserve() = default;
  SpaceReserve(std::string path, std::size_t bytes) : path_(std::move(path)), bytes_(bytes) {}

  // Makes the file hold `bytes` written bytes (no holes: a sparse file frees nothing), or as
  // many as there is room for (RESOURCE_EXHAUSTED then; the part written stays).
  absl::Status Ensure();
  // Removes the file; true if there was one to free.
  bool Release();
  bool held() const { return held_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t bytes_ = 0;
  bool held_ = false;
};

}  // namespace foothold::storage

#endif  // FOOTHOLD_STORAGE_RESERVE_H_
