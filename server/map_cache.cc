#include "server/map_cache.h"

namespace foothold::server {

std::shared_ptr<const LoadedMap> MapCache::Get(int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(id);
  if (it == index_.end()) {
    misses_.fetch_add(1, std::memory_order_relaxed);
    return nullptr;
  }
  hits_.fetch_add(1, std::memory_order_relaxed);
  if (it->second != lru_.begin()) lru_.splice(lru_.begin(), lru_, it->second);
  return *it->second;
}

void MapCache::Put(std::shared_ptr<const LoadedMap> map) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(map->id);
  // A load that read the store before a growth finished must not undo the growth.
  if (it != index_.end() && (*it->second)->version > map->version) return;
  EraseLocked(map->id);
  bytes_ += map->bytes;
  lru_.push_front(std::move(map));
  index_[lru_.front()->id] = lru_.begin();
  while (bytes_ > budget_ && lru_.size() > 1) EraseLocked(lru_.back()->id);
}

void MapCache::Erase(int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  EraseLocked(id);
}

void MapCache::EraseLocked(int64_t id) {
  auto it = index_.find(id);
  if (it == index_.end()) return;
  bytes_ -= (*it->second)->bytes;
  lru_.erase(it->second);
  index_.erase(it);
}

std::size_t MapCache::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}

std::size_t MapCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return lru_.size();
}

}  // namespace foothold::server
