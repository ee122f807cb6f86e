// Serialises a shard's part of a recovery build (build_work.h). Bit-exact (raw little-endian
// doubles and floats), so that the merge sees the very numbers the shard computed and the
// merged map equals a one-process build byte for byte. Read with bounds checks throughout.
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "absl/strings/str_cat.h"
#include "core/pim/internal/build_work.h"

namespace foothold::pim::build {
namespace {

constexpr std::string_view kMagic = "FHPIMSHARD1";

class Writer {
 public:
  template <typename T>
  void Put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    Put<std::uint64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void PutQ(const Eigen::VectorXd& q) {
    Put<std::uint64_t>(static_cast<std::uint64_t>(q.size()));
    out_.append(reinterpret_cast<const char*>(q.data()),
                static_cast<std::size_t>(q.size()) * sizeof(double));
  }
  void PutNeed(const TorqueNeed& n) {
    Put(n.ratio);
    PutVector(n.sufficient);
    PutVector(n.necessary);
  }
  std::string Take() { return std::move(out_); }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T Get() {
    T v{};
    if (Need(sizeof v)) std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  template <typename T>
  std::vector<T> GetVector() {
    const std::uint64_t n = Get<std::uint64_t>();
    std::vector<T> v;
    if (!ok_ || n > (in_.size() - std::min(pos_, in_.size())) / sizeof(T)) {
      ok_ = false;
      return v;
    }
    v.resize(n);
    std::memcpy(v.data(), in_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  Eigen::VectorXd GetQ() {
    const std::vector<double> v = GetVector<double>();
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  TorqueNeed GetNeed() {
    TorqueNeed n;
    n.ratio = Get<float>();
    n.sufficient = GetVector<float>();
    n.necessary = GetVector<float>();
    return n;
  }
  // A count of items each at least `min_bytes` long: bounded by what is left.
  std::uint64_t Count(std::size_t min_bytes) {
    const std::uint64_t n = Get<std::uint64_t>();
    if (!ok_ || n > (in_.size() - std::min(pos_, in_.size())) / std::max<std::size_t>(1, min_bytes))
      ok_ = false;
    return ok_ ? n : 0;
  }
  bool ok() const { return ok_; }
  bool done() const { return ok_ && pos_ == in_.size(); }

 private:
  bool Need(std::size_t n) {
    if (pos_ + n > in_.size()) ok_ = false;
    return ok_;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

void PutPlacement(Writer& w, const Placement& p) {
  w.Put(p.state);
  w.PutVector(p.contacts);
  w.PutVector(p.s);
  w.PutVector(p.parent);
  w.PutVector(p.chord);
  w.PutVector(p.side);
}

Placement GetPlacement(Reader& r) {
  Placement p;
  p.state = r.Get<ContactState>();
  p.contacts = r.GetVector<int>();
  p.s = r.GetVector<double>();
  p.parent = r.GetVector<int>();
  p.chord = r.GetVector<double>();
  p.side = r.GetVector<std::int8_t>();
  return p;
}

void PutEdge(Writer& w, const LocalEdge& e) {
  w.Put(e.from);
  w.Put(e.to);
  w.Put(e.kind);
  w.Put(e.contact);
  w.Put(e.slide.contacts);
  w.Put(e.slide.direction);
  w.Put(e.shift);
  w.Put<std::uint64_t>(e.motion.path.size());
  for (const Eigen::VectorXd& q : e.motion.path) w.PutQ(q);
  w.PutNeed(e.motion.need);
  w.Put(e.motion.travel);
}

LocalEdge GetEdge(Reader& r) {
  LocalEdge e;
  e.from = r.Get<int>();
  e.to = r.Get<int>();
  e.kind = r.Get<EdgeKind>();
  e.contact = r.Get<int>();
  e.slide.contacts = r.Get<ContactState>();
  e.slide.direction = r.Get<int>();
  e.shift = r.Get<double>();
  const std::uint64_t n = r.Count(8);
  for (std::uint64_t i = 0; i < n && r.ok(); ++i) e.motion.path.push_back(r.GetQ());
  e.motion.need = r.GetNeed();
  e.motion.travel = r.Get<double>();
  return e;
}

void PutWork(Writer& w, const StateWork& s) {
  w.Put(s.state);
  w.Put<std::uint64_t>(s.q.size());
  for (std::size_t v = 0; v < s.q.size(); ++v) {
    w.PutQ(s.q[v]);
    PutPlacement(w, s.placements[v]);
    w.PutNeed(s.needs[v]);
  }
  w.PutVector(s.sample_of);
  w.Put<std::uint64_t>(s.edges.size());
  for (const LocalEdge& e : s.edges) PutEdge(w, e);
}

StateWork GetWork(Reader& r) {
  StateWork s;
  s.state = r.Get<ContactState>();
  const std::uint64_t n = r.Count(8);
  for (std::uint64_t v = 0; v < n && r.ok(); ++v) {
    s.q.push_back(r.GetQ());
    s.placements.push_back(GetPlacement(r));
    s.needs.push_back(r.GetNeed());
  }
  s.sample_of = r.GetVector<int>();
  const std::uint64_t m = r.Count(8);
  for (std::uint64_t e = 0; e < m && r.ok(); ++e) s.edges.push_back(GetEdge(r));
  return s;
}

}  // namespace

std::string EncodeShardPart(const ShardPart& part) {
  Writer w;
  w.out_ += kMagic;
  w.Put(part.shard);
  w.Put(part.num_shards);
  w.Put(part.num_states);
  w.PutVector(part.states);
  for (std::size_t i = 0; i < part.states.size(); ++i) {
    PutWork(w, part.work[i]);
    w.Put<std::uint64_t>(part.found[i].size());
    for (const Transition& t : part.found[i]) {
      w.Put(t.state_index);
      w.Put(t.from_state);
      w.Put(t.from_vertex);
      w.Put(t.contact);
      w.Put(t.shift);
      w.PutQ(t.q);
      w.PutNeed(t.need);
    }
  }
  return w.Take();
}

absl::StatusOr<ShardPart> DecodeShardPart(std::string_view bytes) {
  if (bytes.substr(0, kMagic.size()) != kMagic)
    return absl::DataLossError("not a recovery build shard");
  Reader r(bytes.substr(kMagic.size()));
  ShardPart part;
  part.shard = r.Get<int>();
  part.num_shards = r.Get<int>();
  part.num_states = r.Get<int>();
  part.states = r.GetVector<int>();
  for (std::size_t i = 0; i < part.states.size() && r.ok(); ++i) {
    part.work.push_back(GetWork(r));
    const std::uint64_t n = r.Count(8);
    std::vector<Transition> found;
    for (std::uint64_t k = 0; k < n && r.ok(); ++k) {
      Transition t;
      t.state_index = r.Get<int>();
      t.from_state = r.Get<int>();
      t.from_vertex = r.Get<int>();
      t.contact = r.Get<int>();
      t.shift = r.Get<double>();
      t.q = r.GetQ();
      t.need = r.GetNeed();
      found.push_back(std::move(t));
    }
    part.found.push_back(std::move(found));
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
