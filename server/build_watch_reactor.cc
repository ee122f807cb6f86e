#include "server/build_watch_reactor.h"

#include "server/status.h"

namespace foothold::server {

BuildWatchReactor::BuildWatchReactor(std::shared_ptr<BuildJob> job, v1::MapRecord record,
                                     bool existing, RpcGate* gate)
    : job_(std::move(job)), existing_(existing), gate_(gate) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!job_) {
    *event_.mutable_map() = std::move(record);
    event_.set_existing(existing_);
    finished_ = true;
    StartWriteAndFinish(&event_, grpc::WriteOptions(), grpc::Status::OK);
    return;
  }
  token_ = job_->Subscribe([this] { OnJobChanged(); });
  WriteNextLocked();
}

void BuildWatchReactor::OnJobChanged() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  dirty_ = true;
  if (!writing_) WriteNextLocked();
}

void BuildWatchReactor::WriteNextLocked() {
  dirty_ = false;
  BuildJob::Snapshot snap = job_->snapshot();
  if (snap.done) {
    finished_ = true;
    if (snap.status.ok()) {
      *event_.mutable_map() = std::move(snap.record);
      event_.set_existing(existing_);
      StartWriteAndFinish(&event_, grpc::WriteOptions(), grpc::Status::OK);
    } else {
      Finish(ToGrpc(snap.status));
    }
    return;
  }
  *event_.mutable_map() = std::move(snap.record);
  event_.set_existing(existing_);
  writing_ = true;
  StartWrite(&event_);
}

void BuildWatchReactor::OnWriteDone(bool ok) {
  std::lock_guard<std::mutex> lock(mu_);
  writing_ = false;
  if (finished_) return;
  if (!ok) {
    finished_ = true;
    Finish(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed"));
    return;
  }
  if (dirty_ || job_->snapshot().done) WriteNextLocked();
}

void BuildWatchReactor::OnCancel() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  Finish(grpc::Status::CANCELLED);
}

void BuildWatchReactor::OnDone() {
  // Unsubscribe waits for a watcher call in progress, so `this` is not used after delete.
  if (job_ && token_ >= 0) job_->Unsubscribe(token_);
  RpcGate* gate = gate_;
  delete this;
  if (gate != nullptr) gate->Exit();
}

}  // namespace foothold::server
