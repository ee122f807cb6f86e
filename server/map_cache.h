// Loaded maps kept in memory, least recently used evicted first once the byte budget is
// exceeded. Entries are shared_ptrs: evicting a map that a plan is using only drops the
// cache's reference. Keyed by map id, which is never reused. Thread-safe.
#ifndef FOOTHOLD_SERVER_MAP_CACHE_H_
#define FOOTHOLD_SERVER_MAP_CACHE_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "server/any_map.h"

namespace foothold::server {

class MapCache {
 public:
  explicit MapCache(std::size_t budget_bytes) : budget_(budget_bytes) {}

  std::shared_ptr<const LoadedMap> Get(int64_t id);
  // Inserts (or replaces) and evicts down to the budget; the newest entry always stays, even
  // if it alone is over budget, so that a big map still serves. An entry never replaces a
  // newer version of its map (LoadedMap::version).
  void Put(std::shared_ptr<const LoadedMap> map);
  void Erase(int64_t id);

  std::size_t bytes() const;
  std::size_t size() const;
  std::size_t budget() const { return budget_; }
  // Lookups that found the map loaded, and those that did not (metrics).
  std::uint64_t hits() const { return hits_.load(std::memory_order_relaxed); }
  std::uint64_t misses() const { return misses_.load(std::memory_order_relaxed); }

 private:
  using Lru = std::list<std::shared_ptr<const LoadedMap>>;
  void EraseLocked(int64_t id);

  const std::size_t budget_;
  mutable std::mutex mu_;
  Lru lru_;  // front: most recently used
  std::unordered_map<int64_t, Lru::iterator> index_;
  std::size_t bytes_ = 0;
  std::atomic<std::uint64_t> hits_{0};
  std::atomic<std::uint64_t> misses_{0};
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_MAP_CACHE_H_
