#include "server/artifacts_service.h"

#include <fmt/format.h>

#include <string>

#include "server/map_artifact.h"
#include "server/records.h"
#include "server/rpc_log.h"
#include "server/status.h"
#include "server/validate.h"

namespace foothold::server {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

// Streams `bytes` in chunks (or only an error); exits the gate when done if it entered it.
class ChunkWriter final : public grpc::ServerWriteReactor<v1::ArtifactChunk> {
 public:
  ChunkWriter(RpcGate* gate, absl::StatusOr<std::string> bytes, std::string content_id)
      : gate_(gate) {
    if (!bytes.ok()) {
      LogRpcError("ExportArtifact", bytes.status());
      Finish(ToGrpc(bytes.status()));
      return;
    }
    bytes_ = *std::move(bytes);
    chunk_.set_content_id(std::move(content_id));
    chunk_.set_total_bytes(static_cast<int64_t>(bytes_.size()));
    Next();
  }
  void OnWriteDone(bool ok) override {
    if (!ok) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "the client went away"));
      return;
    }
    chunk_.Clear();
    Next();
  }
  void OnDone() override {
    if (gate_ != nullptr) gate_->Exit();
    delete this;
  }

 private:
  void Next() {
    if (offset_ >= bytes_.size() && offset_ > 0) {
      Finish(grpc::Status::OK);
      return;
    }
    const std::size_t n = std::min(kChunkBytes, bytes_.size() - offset_);
    chunk_.set_data(bytes_.substr(offset_, n));
    offset_ += std::max<std::size_t>(n, 1);
    StartWrite(&chunk_);
  }

  RpcGate* gate_;
  std::string bytes_;
  std::size_t offset_ = 0;
  v1::ArtifactChunk chunk_;
};

// Collects the chunks, then verifies and imports the whole artifact.
class ChunkReader final : public grpc::ServerReadReactor<v1::ImportArtifactChunk> {
 public:
  ChunkReader(RpcGate* gate, storage::Store& store, MapManager& maps, std::size_t max_bytes,
              v1::ImportArtifactResponse* response)
      : gate_(gate), store_(store), maps_(maps), max_bytes_(max_bytes), response_(response) {
    StartRead(&chunk_);
  }
  void OnReadDone(bool ok) override {
    if (ok) {
      if (first_) name_ = chunk_.name();
      first_ = false;
      if (bytes_.size() + chunk_.data().size() > max_bytes_) {
        Fail(absl::ResourceExhaustedError(
            fmt::format("artifact is larger than this daemon accepts ({} MiB; --map-max-mb)",
                        max_bytes_ >> 20)));
        return;
      }
      bytes_ += chunk_.data();
      StartRead(&chunk_);
      return;
    }
    absl::StatusOr<Imported> imported = ImportArtifact(store_, maps_, bytes_, name_);
    if (!imported.ok()) {
      Fail(imported.status());
      return;
    }
    *response_->mutable_map() = RecordFromRow(imported->result.map);
    response_->set_existing(imported->result.existing);
    response_->set_content_id(imported->content_id);
    Finish(grpc::Status::OK);
  }
  void OnDone() override {
    gate_->Exit();
    delete this;
  }

 private:
  void Fail(const absl::Status& status) {
    LogRpcError("ImportArtifact", status);
    Finish(ToGrpc(status));
  }

  RpcGate* gate_;
  storage::Store& store_;
  MapManager& maps_;
  const std::size_t max_bytes_;
  v1::ImportArtifactResponse* response_;
  v1::ImportArtifactChunk chunk_;
  std::string bytes_;
  std::string name_;
  bool first_ = true;
};

// Answers an import with an error before reading anything.
class RefusedReader final : public grpc::ServerReadReactor<v1::ImportArtifactChunk> {
 public:
  explicit RefusedReader(const absl::Status& status) {
    LogRpcError("ImportArtifact", status);
    Finish(ToGrpc(status));
  }
  void OnDone() override { delete this; }
};

}  // namespace

grpc::ServerWriteReactor<v1::ArtifactChunk>* ArtifactsService::ExportArtifact(
    grpc::CallbackServerContext*, const v1::ExportArtifactRequest* request) {
  if (!gate_.Enter()) return new ChunkWriter(nullptr, RpcGate::ClosedStatus(), "");
  if (absl::Status name = ValidateName("name", request->name()); !name.ok()) {
    return new ChunkWriter(&gate_, name, "");
  }
  absl::StatusOr<storage::MapArtifact> artifact = ArtifactOf(store_, request->name());
  if (!artifact.ok()) return new ChunkWriter(&gate_, artifact.status(), "");
  return new ChunkWriter(&gate_, storage::EncodeArtifact(*artifact), storage::ContentId(*artifact));
}

grpc::ServerReadReactor<v1::ImportArtifactChunk>* ArtifactsService::ImportArtifact(
    grpc::CallbackServerContext* ctx, v1::ImportArtifactResponse* response) {
  if (absl::Status auth = auth_.Check(*ctx, "ImportArtifact"); !auth.ok()) {
    return new RefusedReader(auth);
  }
  if (!gate_.Enter()) return new RefusedReader(RpcGate::ClosedStatus());
  return new ChunkReader(&gate_, store_, maps_, max_bytes_, response);
}

}  // namespace foothold::server
