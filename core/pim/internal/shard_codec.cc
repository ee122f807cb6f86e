// Serialises a shard's part of a recovery build (build_work.h). Bit-exact (raw little-endian
// doubles and floats), so that the merge sees the very numbers the shard computed and the
// merged map equals a one-process build byte for byte. Read with bounds checks throughout.
#include <algorithm>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "absl/strings/str_cat.h"
#include "core/common/byte_io.h"
#include "core/pim/internal/build_work.h"

namespace foothold::pim::build {
namespace {

constexpr std::string_view kMagic = "FHPIMSHARD1";

// Writes each field as its raw bytes (little-endian on every platform we build for); a vector as
// its u64 length, then its items.
class Writer {
 public:
  template <typename T>
  void Field(const T& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      Bytes(&v, sizeof v);
    } else {
      Fields(*this, v);  // a record: its fields in order (below)
    }
  }
  template <typename T>
  void Field(const std::vector<T>& v) {
    Count(v.size());
    if constexpr (std::is_trivially_copyable_v<T>) {
      Bytes(v.data(), v.size() * sizeof(T));
    } else {
      for (const T& item : v) Field(item);
    }
  }
  void Field(const Eigen::VectorXd& q) {
    Count(static_cast<std::uint64_t>(q.size()));
    Bytes(q.data(), static_cast<std::size_t>(q.size()) * sizeof(double));
  }
  template <typename... T>
  void All(const T&... fields) {
    (Field(fields), ...);
  }
  std::uint64_t Count(std::uint64_t n) {
    Field(n);
    return n;
  }
  void Raw(std::string_view bytes) { out_.Raw(bytes); }
  bool ok() const { return true; }
  std::string Take() { return out_.Take(); }

 private:
  void Bytes(const void* data, std::size_t n) {
    out_.Raw(std::string_view(static_cast<const char*>(data), n));
  }
  ByteWriter out_;
};

// Reads what Writer writes, bounds-checked: past the end (or a count larger than the bytes
// left) it stops and ok() turns false.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  void Field(T& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      v = T{};
      Bytes(&v, sizeof v);
    } else {
      Fields(*this, v);
    }
  }
  template <typename T>
  void Field(std::vector<T>& v) {
    v.clear();
    if constexpr (std::is_trivially_copyable_v<T>) {
      std::uint64_t n = 0;
      Field(n);
      if (!ok_ || n > Left() / sizeof(T)) {
        ok_ = false;
        return;
      }
      v.resize(n);
      Bytes(v.data(), n * sizeof(T));
    } else {
      const std::uint64_t n = Count(0);
      for (std::uint64_t i = 0; i < n && ok_; ++i) Field(v.emplace_back());
    }
  }
  void Field(Eigen::VectorXd& q) {
    std::vector<double> v;
    Field(v);
    q = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  template <typename... T>
  void All(T&... fields) {
    (Field(fields), ...);
  }
  // A count of items each at least 8 bytes long: bounded by what is left (the argument is
  // Writer's, the count it writes).
  std::uint64_t Count(std::uint64_t) {
    std::uint64_t n = 0;
    Field(n);
    if (!ok_ || n > Left() / 8) ok_ = false;
    return ok_ ? n : 0;
  }
  bool ok() const { return ok_; }
  bool done() const { return ok_ && in_.remaining() == 0; }

 private:
  std::size_t Left() const { return in_.remaining(); }
  void Bytes(void* data, std::size_t n) {
    std::string_view raw;
    if (ok_ && in_.Raw(n, raw)) {
      if (n > 0) std::memcpy(data, raw.data(), n);  // an empty vector's data() may be null
    } else {
      ok_ = false;
    }
  }
  ByteReader in_;
  bool ok_ = true;
};

// The records' fields in their order in the bytes: one list for writing (Io = Writer, R const)
// and reading (Io = Reader).
template <typename R, typename T>
concept RecordOf = std::same_as<std::remove_const_t<R>, T>;

template <typename Io, RecordOf<TorqueNeed> R>
void Fields(Io& io, R& n) {
  io.All(n.ratio, n.sufficient, n.necessary);
}

template <typename Io, RecordOf<Placement> R>
void Fields(Io& io, R& p) {
  io.All(p.state, p.contacts, p.s, p.parent, p.chord, p.side);
}

template <typename Io, RecordOf<LocalEdge> R>
void Fields(Io& io, R& e) {
  io.All(e.from, e.to, e.kind, e.contact, e.slide.contacts, e.slide.direction, e.shift,
         e.motion.path, e.motion.need, e.motion.travel);
}

template <typename Io, RecordOf<Transition> R>
void Fields(Io& io, R& t) {
  io.All(t.state_index, t.from_state, t.from_vertex, t.contact, t.shift, t.q, t.need);
}

// A state's vertices go one by one (pose, placement, need), then its samples and edges.
template <typename Io, RecordOf<StateWork> R>
void Fields(Io& io, R& s) {
  io.Field(s.state);
  const std::uint64_t n = io.Count(s.q.size());
  for (std::size_t v = 0; v < n && io.ok(); ++v) {
    if constexpr (!std::is_const_v<R>) {  // grown as read: a count that lies allocates nothing
      s.q.emplace_back();
      s.placements.emplace_back();
      s.needs.emplace_back();
    }
    io.Field(s.q[v]);
    io.Field(s.placements[v]);
    io.Field(s.needs[v]);
  }
  io.Field(s.sample_of);
  io.Field(s.edges);
}

}  // namespace

std::string EncodeShardPart(const ShardPart& part) {
  Writer w;
  w.Raw(kMagic);
  w.All(part.shard, part.num_shards, part.num_states, part.states);
  for (std::size_t i = 0; i < part.states.size(); ++i) {
    w.Field(part.work[i]);
    w.Field(part.found[i]);
  }
  return w.Take();
}

absl::StatusOr<ShardPart> DecodeShardPart(std::string_view bytes) {
  if (bytes.substr(0, kMagic.size()) != kMagic)
    return absl::DataLossError("not a recovery build shard");
  Reader r(bytes.substr(kMagic.size()));
  ShardPart part;
  r.All(part.shard, part.num_shards, part.num_states, part.states);
  for (std::size_t i = 0; i < part.states.size() && r.ok(); ++i) {
    r.Field(part.work.emplace_back());
    r.Field(part.found.emplace_back());
  }
  if (!r.done()) return absl::DataLossError("recovery build shard is truncated or malformed");
  for (std::size_t i = 0; i < part.states.size(); ++i) {
    const StateWork& w = part.work[i];
    const bool consistent = part.states[i] >= 0 && part.states[i] < part.num_states &&
                            w.state == static_cast<ContactState>(part.states[i] + 1) &&
                            w.sample_of.size() == w.q.size();
    if (!consistent)
      return absl::DataLossError(
          absl::StrCat("recovery build shard: state ", i, " is inconsistent"));
  }
  return part;
}

}  // namespace foothold::pim::build
