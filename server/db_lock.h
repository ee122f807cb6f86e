// One footholdd per database: an exclusive advisory lock on DB.lock, held for the daemon's
// life. Two daemons on one SQLite file would each cache maps the other deletes or rebuilds, so
// the second is refused at start with the first one's pid.
#ifndef FOOTHOLD_SERVER_DB_LOCK_H_
#define FOOTHOLD_SERVER_DB_LOCK_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace foothold::server {

class DbLock {
 public:
  static absl::StatusOr<std::unique_ptr<DbLock>> Acquire(const std::string& db_path);
  ~DbLock();
  DbLock(const DbLock&) = delete;
  DbLock& operator=(const DbLock&) = delete;

 private:
  explicit DbLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_DB_LOCK_H_
