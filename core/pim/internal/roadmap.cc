#include "core/pim/internal/roadmap.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/common/byte_io.h"
#include "core/pim/internal/roadmap_check.h"

namespace foothold::pim {
namespace {

constexpr char kMagic[] = "FHPIM";  // + format version byte
// Version 2 adds the build's stability margin after the seed; version 1 maps were built
// without one (margin 0) and still load. Version 3 adds the robot's fingerprint after the
// margin (model_fingerprint.h); older maps load with none recorded (0). Version 4 adds the
// coarsest step of an adaptive lattice after the fingerprint; a map on a regular lattice is
// still written as version 3, so its bytes are what they were.
constexpr std::uint8_t kVersion = 4;
constexpr std::uint8_t kRegularLatticeVersion = 3;
constexpr std::uint8_t kOldestVersion = 1;
constexpr std::uint32_t kMaxCount = 1u << 28;

void WriteVector(ByteWriter& w, const Eigen::VectorXd& v) {
  w.U32(static_cast<std::uint32_t>(v.size()));
  for (double x : v) w.F64(x);
}
bool ReadVector(ByteReader& r, Eigen::VectorXd& v, std::uint32_t expected) {
  std::uint32_t n = 0;
  if (!r.U32(n) || n != expected) return false;
  v.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!r.F64(v[i])) return false;
  }
  return true;
}

void WriteNeed(ByteWriter& w, const TorqueNeed& need) {
  w.F32(need.ratio);
  for (float x : need.sufficient) w.F32(x);
  for (float x : need.necessary) w.F32(x);
}
bool ReadNeed(ByteReader& r, TorqueNeed& need, int joints) {
  need.sufficient.resize(joints);
  need.necessary.resize(static_cast<std::size_t>(joints) * kNumCaps);
  if (!r.F32(need.ratio)) return false;
  for (float& x : need.sufficient) {
    if (!r.F32(x)) return false;
  }
  for (float& x : need.necessary) {
    if (!r.F32(x)) return false;
  }
  return true;
}

void WriteString(ByteWriter& w, const std::string& s) {
  w.U32(static_cast<std::uint32_t>(s.size()));
  w.Raw(s);
}
bool ReadString(ByteReader& r, std::string& s) {
  std::uint32_t n = 0;
  std::string_view raw;
  if (!r.U32(n) || n > 4096 || !r.Raw(n, raw)) return false;
  s.assign(raw);
  return true;
}

absl::Status Corrupt(const char* what) {
  return absl::DataLossError(absl::StrCat("recovery map bytes are corrupt: ", what));
}

// The magic, a version this build reads and the checksum over everything before it.
absl::StatusOr<std::uint8_t> CheckFraming(std::string_view bytes) {
  if (bytes.size() < 6 + 8 || bytes.substr(0, 5) != std::string_view(kMagic, 5)) {
    return Corrupt("not a recovery map (bad magic)");
  }
  const std::uint8_t version = static_cast<std::uint8_t>(bytes[5]);
  if (version < kOldestVersion || version > kVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        "recovery map format version ", static_cast<int>(version),
        " is not supported (this build reads versions ", kOldestVersion, " to ", kVersion, ")"));
  }
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  ByteReader tail(bytes.substr(bytes.size() - 8));
  std::uint64_t checksum = 0;
  if (!tail.U64(checksum) || checksum != Fnv1a64(body)) return Corrupt("checksum mismatch");
  return version;
}

// What the map was built with, and the sizes every pose and need in the tables have.
struct Header {
  RecoveryMapInfo info;
  std::uint32_t joints = 0;  // entries of each build limit and torque need
  std::uint32_t dofs = 0;    // values of each pose
};

absl::StatusOr<Header> ReadHeader(ByteReader& r, std::uint8_t version) {
  Header h;
  {
    // The joint count sizes the build limits that precede it: read it ahead.
    ByteReader peek = r;
    std::string skip;
    if (!ReadString(peek, skip) || !ReadString(peek, skip) || !peek.U32(h.joints) ||
        h.joints > 64) {
      return Corrupt("header");
    }
  }
  RecoveryMapInfo& info = h.info;
  std::uint8_t invariant = 0;
  if (!ReadString(r, info.robot) || !ReadString(r, info.surface) ||
      !ReadVector(r, info.build_limits, h.joints) || !r.F64(info.lattice_step) ||
      !r.F64(info.resolution) || !r.U8(invariant) || !r.U64(info.seed) ||
      (version >= 2 && !r.F64(info.stability_margin)) ||
      (version >= 3 && !r.U64(info.model_fingerprint)) ||
      (version >= 4 && !r.F64(info.coarsest_step))) {
    return Corrupt("header");
  }
  if (!(info.stability_margin >= 0.0 && info.stability_margin <= 1.0)) {
    return Corrupt("stability margin");
  }
  info.translation_invariant = invariant != 0;
  if (!r.U32(h.dofs) || h.dofs > 64) return Corrupt("vertex table");
  return h;
}

bool ReadPose(ByteReader& r, Eigen::VectorXd& q, std::uint32_t dofs) {
  q.resize(dofs);
  for (std::uint32_t i = 0; i < dofs; ++i) {
    if (!r.F64(q[i])) return false;
  }
  return true;
}

absl::StatusOr<std::vector<Vertex>> ReadVertices(ByteReader& r, const Header& h) {
  const int joints = static_cast<int>(h.joints);
  std::uint32_t count = 0;
  if (!r.U32(count) || count > kMaxCount) return Corrupt("vertex table");
  if (count > r.remaining() / MinVertexBytes(static_cast<int>(h.dofs), joints)) {
    return Corrupt("more vertices than bytes");
  }
  std::vector<Vertex> vertices(count);
  for (Vertex& v : vertices) {
    std::uint8_t lattice = 0;
    if (!r.U32(v.state) || !r.U8(lattice) || !ReadPose(r, v.q, h.dofs) ||
        !ReadNeed(r, v.need, joints)) {
      return Corrupt("vertex");
    }
    v.lattice = lattice != 0;
  }
  return vertices;
}

absl::StatusOr<Edge> ReadEdge(ByteReader& r, const Header& h, std::uint32_t num_vertices) {
  Edge e;
  std::uint32_t from = 0, to = 0, steps = 0;
  std::uint8_t kind = 0, contact = 0, direction = 0;
  if (!r.U32(from) || !r.U32(to) || !r.U8(kind) || !r.U8(contact) || !r.U32(e.sliding) ||
      !r.U8(direction) || !r.F32(e.travel) || !r.F64(e.shift) ||
      !ReadNeed(r, e.need, static_cast<int>(h.joints)) || !r.U32(steps)) {
    return Corrupt("edge");
  }
  if (from >= num_vertices || to >= num_vertices || kind > 3 || steps > 4096) {
    return Corrupt("edge refers outside the map");
  }
  e.from = static_cast<std::int32_t>(from);
  e.to = static_cast<std::int32_t>(to);
  e.kind = static_cast<EdgeKind>(kind);
  e.contact = static_cast<std::int8_t>(contact);
  e.direction = static_cast<std::int8_t>(direction);
  e.path.resize(steps);
  for (Eigen::VectorXd& q : e.path) {
    if (!ReadPose(r, q, h.dofs)) return Corrupt("edge path");
  }
  return e;
}

absl::StatusOr<std::vector<Edge>> ReadEdges(ByteReader& r, const Header& h,
                                            std::uint32_t num_vertices) {
  std::uint32_t count = 0;
  if (!r.U32(count) || count > kMaxCount) return Corrupt("edge table");
  if (count > r.remaining() / MinEdgeBytes(static_cast<int>(h.joints))) {
    return Corrupt("more edges than bytes");
  }
  std::vector<Edge> edges;
  edges.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    absl::StatusOr<Edge> e = ReadEdge(r, h, num_vertices);
    if (!e.ok()) return e.status();
    edges.push_back(*std::move(e));
  }
  return edges;
}

}  // namespace

Roadmap::Roadmap(RecoveryMapInfo info, std::vector<Vertex> vertices, std::vector<Edge> edges)
    : info_(std::move(info)), vertices_(std::move(vertices)), edges_(std::move(edges)) {
  std::stable_sort(edges_.begin(), edges_.end(), [](const Edge& a, const Edge& b) {
    return std::tie(a.from, a.to, a.kind) < std::tie(b.from, b.to, b.kind);
  });
  Index();
}

void Roadmap::Index() {
  offsets_.assign(vertices_.size() + 1, 0);
  for (const Edge& e : edges_) ++offsets_[e.from + 1];
  for (std::size_t v = 0; v < vertices_.size(); ++v) offsets_[v + 1] += offsets_[v];
  by_state_.clear();
  for (int v = 0; v < static_cast<int>(vertices_.size()); ++v) {
    const ContactState s = vertices_[v].state;
    if (by_state_.size() <= s) by_state_.resize(s + 1);
    by_state_[s].push_back(v);
  }
}

const std::vector<int>& Roadmap::VerticesIn(ContactState state) const {
  static const std::vector<int> kNone;
  return state < by_state_.size() ? by_state_[state] : kNone;
}

// Each heap block costs malloc's header and rounding too (about 8 bytes in glibc): leaving it
// out undercounted a map by 12 % (measured with mallinfo2; now within 2 %).
constexpr std::size_t kBlock = 8;

std::size_t VertexBytes(const Eigen::VectorXd& q, const TorqueNeed& need) {
  return sizeof(Vertex) + q.size() * sizeof(double) + 3 * kBlock +
         (need.sufficient.capacity() + need.necessary.capacity()) * sizeof(float);
}

std::size_t EdgeBytes(const TorqueNeed& need, const std::vector<Eigen::VectorXd>& path) {
  std::size_t bytes = sizeof(Edge) + (path.empty() ? 2 : 3) * kBlock +
                      (need.sufficient.capacity() + need.necessary.capacity()) * sizeof(float);
  for (const Eigen::VectorXd& q : path) bytes += sizeof(q) + q.size() * sizeof(double) + kBlock;
  return bytes;
}

std::size_t Roadmap::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + offsets_.capacity() * sizeof(int);
  for (const Vertex& v : vertices_) bytes += VertexBytes(v.q, v.need);
  for (const Edge& e : edges_) bytes += EdgeBytes(e.need, e.path);
  for (const auto& list : by_state_) bytes += sizeof(list) + list.capacity() * sizeof(int);
  return bytes;
}

std::string Roadmap::Serialize() const {
  ByteWriter w;
  w.Raw(std::string_view(kMagic, 5));
  const bool adaptive = info_.coarsest_step != 0.0;
  w.U8(adaptive ? kVersion : kRegularLatticeVersion);
  WriteString(w, info_.robot);
  WriteString(w, info_.surface);
  WriteVector(w, info_.build_limits);
  w.F64(info_.lattice_step);
  w.F64(info_.resolution);
  w.U8(info_.translation_invariant ? 1 : 0);
  w.U64(info_.seed);
  w.F64(info_.stability_margin);
  w.U64(info_.model_fingerprint);
  if (adaptive) w.F64(info_.coarsest_step);
  const auto dofs = vertices_.empty() ? 0u : static_cast<std::uint32_t>(vertices_[0].q.size());
  w.U32(dofs);
  w.U32(static_cast<std::uint32_t>(vertices_.size()));
  for (const Vertex& v : vertices_) {
    w.U32(v.state);
    w.U8(v.lattice ? 1 : 0);
    for (double x : v.q) w.F64(x);
    WriteNeed(w, v.need);
  }
  w.U32(static_cast<std::uint32_t>(edges_.size()));
  for (const Edge& e : edges_) {
    w.U32(static_cast<std::uint32_t>(e.from));
    w.U32(static_cast<std::uint32_t>(e.to));
    w.U8(static_cast<std::uint8_t>(e.kind));
    w.U8(static_cast<std::uint8_t>(e.contact));
    w.U32(e.sliding);
    w.U8(static_cast<std::uint8_t>(e.direction));
    w.F32(e.travel);
    w.F64(e.shift);
    WriteNeed(w, e.need);
    w.U32(static_cast<std::uint32_t>(e.path.size()));
    for (const Eigen::VectorXd& q : e.path) {
      for (double x : q) w.F64(x);
    }
  }
  const std::uint64_t checksum = Fnv1a64(w.bytes());
  w.U64(checksum);
  return w.Take();
}

absl::StatusOr<Roadmap> Roadmap::Deserialize(std::string_view bytes) {
  absl::StatusOr<std::uint8_t> version = CheckFraming(bytes);
  if (!version.ok()) return version.status();
  // The body between the version byte and the checksum.
  ByteReader r(bytes.substr(6, bytes.size() - 6 - 8));
  absl::StatusOr<Header> header = ReadHeader(r, *version);
  if (!header.ok()) return header.status();
  absl::StatusOr<std::vector<Vertex>> vertices = ReadVertices(r, *header);
  if (!vertices.ok()) return vertices.status();
  absl::StatusOr<std::vector<Edge>> edges =
      ReadEdges(r, *header, static_cast<std::uint32_t>(vertices->size()));
  if (!edges.ok()) return edges.status();
  if (r.remaining() != 0) return Corrupt("trailing bytes");
  if (absl::Status parts = CheckRoadmapParts(header->info, *vertices, *edges); !parts.ok()) {
    return parts;
  }
  return Roadmap(std::move(header->info), *std::move(vertices), *std::move(edges));
}

}  // namespace foothold::pim
