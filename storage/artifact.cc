#include "storage/artifact.h"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "storage/sha256.h"

namespace foothold::storage {
namespace {

using json = nlohmann::json;

constexpr std::string_view kMapMagic = "FOOTHOLD-MAP 1\n";
constexpr std::string_view kShardMagic = "FOOTHOLD-SHARD 1\n";
constexpr std::string_view kTrailerTag = "SHA256 ";
constexpr std::size_t kLengthBytes = 8;
constexpr std::size_t kTrailerBytes = 7 + 64 + 1;
// A header holds a URDF and a surface: generous, but a bound before anything is allocated.
constexpr uint64_t kMaxHeaderBytes = uint64_t{64} << 20;

void PutU64(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

uint64_t GetU64(std::string_view in) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(in[static_cast<std::size_t>(i)]);
  return v;
}

json HeaderJson(const MapArtifact& a) {
  return json{
      {"name", a.name},
      {"kind", std::string(KindName(a.spec))},
      {"params", json::parse(SpecToJson(a.spec))},
      {"surface", {{"name", a.surface_name}, {"json", a.surface_json}}},
      {"robot",
       {{"name", a.robot_name}, {"urdf", a.robot_urdf}, {"contacts", a.robot_contacts_json}}},
      {"stats", a.stats_json},
      {"build_seconds", a.build_seconds},
      {"blob_bytes", a.blob.size()},
      {"blob_sha256", Sha256Hex(a.blob)},
      {"content_id", ContentId(a)}};
}

// The header's field as a string; DataLoss naming it otherwise.
absl::StatusOr<std::string> Text(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_string()) {
    return absl::DataLossError(absl::StrCat("artifact header: '", key, "' is missing or not text"));
  }
  return j.at(key).get<std::string>();
}

absl::StatusOr<MapArtifact> FromHeader(const json& h) {
  MapArtifact a;
  absl::StatusOr<std::string> name = Text(h, "name"), kind = Text(h, "kind"),
                              stats = Text(h, "stats");
  if (!name.ok()) return name.status();
  if (!kind.ok()) return kind.status();
  if (!stats.ok()) return stats.status();
  if (!h.contains("params") || !h.contains("surface") || !h.contains("robot")) {
    return absl::DataLossError("artifact header: params, surface or robot missing");
  }
  absl::StatusOr<MapSpec> spec = SpecFromJson(*kind, h.at("params").dump());
  if (!spec.ok())
    return absl::DataLossError(absl::StrCat("artifact header: ", spec.status().message()));
  absl::StatusOr<std::string> sname = Text(h.at("surface"), "name"),
                              sjson = Text(h.at("surface"), "json"),
                              rname = Text(h.at("robot"), "name"),
                              urdf = Text(h.at("robot"), "urdf"),
                              contacts = Text(h.at("robot"), "contacts");
  for (const auto* s : {&sname, &sjson, &rname, &urdf, &contacts}) {
    if (!s->ok()) return s->status();
  }
  if (!h.contains("build_seconds") || !h.at("build_seconds").is_number() ||
      !std::isfinite(h.at("build_seconds").get<double>())) {
    return absl::DataLossError("artifact header: 'build_seconds' is missing or not a number");
  }
  a.name = *name;
  a.spec = *spec;
  a.stats_json = *stats;
  a.surface_name = *sname;
  a.surface_json = *sjson;
  a.robot_name = *rname;
  a.robot_urdf = *urdf;
  a.robot_contacts_json = *contacts;
  a.build_seconds = h.at("build_seconds").get<double>();
  if (RobotOf(a.spec) != a.robot_name) {
    return absl::DataLossError(absl::StrCat("artifact header: the parameters name robot '",
                                            RobotOf(a.spec), "' but the artifact carries '",
                                            a.robot_name, "'"));
  }
  return a;
}

}  // namespace

std::string SurfaceHash(const MapArtifact& a) { return Sha256Hex(a.surface_json); }

std::string RobotHash(const MapArtifact& a) {
  if (a.robot_name.empty()) return "";
  return Sha256Hex(absl::StrCat(a.robot_urdf, "\n", a.robot_contacts_json));
}

std::string ContentId(const MapArtifact& a) {
  return Sha256Hex(
      absl::StrCat(BuildKey(a.spec, SurfaceHash(a), RobotHash(a)), "\n", Sha256Hex(a.blob)));
}

namespace {

std::string Encode(const MapArtifact& a, std::string_view magic, const json& extra) {
  json h = HeaderJson(a);
  for (const auto& [key, value] : extra.items()) h[key] = value;
  const std::string header = h.dump();  // std::map keys: sorted, canonical
  std::string out;
  out.reserve(magic.size() + kLengthBytes + header.size() + a.blob.size() + kTrailerBytes);
  out += magic;
  PutU64(out, header.size());
  out += header;
  out += a.blob;
  const std::string digest = Sha256Hex(out);
  out += absl::StrCat(std::string(kTrailerTag), digest, "\n");
  return out;
}

// `what`: "map artifact" or "build shard", for messages; `header_out` gets the whole header.
absl::StatusOr<MapArtifact> Decode(std::string_view bytes, std::string_view magic,
                                   std::string_view what, json* header_out) {
  const std::string_view prefix = magic.substr(0, magic.find(' ') + 1);
  if (bytes.substr(0, prefix.size()) != prefix) {
    if (bytes.substr(0, 9) == "FOOTHOLD-") {
      return absl::InvalidArgumentError(absl::StrCat(
          "not a foothold ", std::string(what),
          " (a file of another kind: ", std::string(bytes.substr(0, bytes.find(' '))), ")"));
    }
    return absl::InvalidArgumentError(absl::StrCat("not a foothold ", std::string(what), " (no ",
                                                   std::string(prefix.substr(0, prefix.size() - 1)),
                                                   " header)"));
  }
  if (bytes.substr(0, magic.size()) != magic) {
    return absl::InvalidArgumentError(
        absl::StrCat(std::string(what), " of another format version; this build reads version 1"));
  }
  const std::size_t fixed = magic.size() + kLengthBytes;
  if (bytes.size() < fixed + kTrailerBytes) {
    return absl::DataLossError(
        absl::StrCat(std::string(what), " is truncated: ", bytes.size(), " bytes"));
  }
  const uint64_t header_bytes = GetU64(bytes.substr(magic.size(), kLengthBytes));
  if (header_bytes > kMaxHeaderBytes || fixed + header_bytes + kTrailerBytes > bytes.size()) {
    return absl::DataLossError(absl::StrCat(std::string(what),
                                            " is truncated or corrupt: its header claims ",
                                            header_bytes, " bytes, the file has ", bytes.size()));
  }
  const std::string_view body = bytes.substr(0, bytes.size() - kTrailerBytes);
  const std::string_view trailer = bytes.substr(bytes.size() - kTrailerBytes);
  if (trailer.substr(0, kTrailerTag.size()) != kTrailerTag || trailer.back() != '\n') {
    return absl::DataLossError(
        absl::StrCat(std::string(what), " is truncated or corrupt: no checksum at its end"));
  }
  const std::string_view stored = trailer.substr(kTrailerTag.size(), 64);
  if (Sha256Hex(body) != stored) {
    return absl::DataLossError(absl::StrCat(std::string(what), " is corrupt: its SHA-256 is ",
                                            Sha256Hex(body).substr(0, 12), ", the file says ",
                                            std::string(stored.substr(0, 12))));
  }
  json header = json::parse(body.substr(fixed, header_bytes), nullptr, false);
  if (header.is_discarded() || !header.is_object()) {
    return absl::DataLossError("artifact header is not a JSON object");
  }
  absl::StatusOr<MapArtifact> a = FromHeader(header);
  if (!a.ok()) return a.status();
  const std::string_view blob = body.substr(fixed + header_bytes);
  if (!header.contains("blob_bytes") || !header.at("blob_bytes").is_number_unsigned() ||
      header.at("blob_bytes").get<uint64_t>() != blob.size()) {
    return absl::DataLossError(
        absl::StrCat("artifact blob has ", blob.size(), " bytes, the header says otherwise"));
  }
  a->blob = std::string(blob);
  absl::StatusOr<std::string> id = Text(header, "content_id");
  if (!id.ok()) return id.status();
  if (*id != ContentId(*a)) {
    return absl::DataLossError("artifact content id does not match its inputs and blob");
  }
  *header_out = std::move(header);
  return a;
}

}  // namespace

std::string EncodeArtifact(const MapArtifact& a) { return Encode(a, kMapMagic, json::object()); }

absl::StatusOr<MapArtifact> DecodeArtifact(std::string_view bytes) {
  json header;
  return Decode(bytes, kMapMagic, "map artifact", &header);
}

std::string EncodeShardFile(const ShardFile& s) {
  return Encode(s.artifact, kShardMagic, json{{"shard", s.shard}, {"num_shards", s.num_shards}});
}

absl::StatusOr<ShardFile> DecodeShardFile(std::string_view bytes) {
  json header;
  absl::StatusOr<MapArtifact> a = Decode(bytes, kShardMagic, "build shard", &header);
  if (!a.ok()) return a.status();
  if (!header.contains("shard") || !header["shard"].is_number_integer() ||
      !header.contains("num_shards") || !header["num_shards"].is_number_integer()) {
    return absl::DataLossError("build shard header: shard or num_shards missing");
  }
  return ShardFile{*std::move(a), header["shard"].get<int>(), header["num_shards"].get<int>()};
}

}  // namespace foothold::storage
