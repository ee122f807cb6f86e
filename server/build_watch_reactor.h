// The server side of BuildMap and WatchMap: streams a build's record as it changes (at most
// one write in flight; a burst of progress collapses into the latest), then ends with the
// build's status. The client going away only stops the stream, never the build.
#ifndef FOOTHOLD_SERVER_BUILD_WATCH_REACTOR_H_
#define FOOTHOLD_SERVER_BUILD_WATCH_REACTOR_H_

#include <grpcpp/grpcpp.h>

#include <memory>
#include <mutex>

#include "foothold/v1/maps.pb.h"
#include "server/build_job.h"
#include "server/rpc_gate.h"

namespace foothold::server {

class BuildWatchReactor final : public grpc::ServerWriteReactor<v1::BuildMapEvent> {
 public:
  // With a job: follow it. Without: send `record` once and finish (a map that is already
  // ready, failed or cancelled).
  // `gate` (entered by the caller) is exited when the RPC is done.
  BuildWatchReactor(std::shared_ptr<BuildJob> job, v1::MapRecord record, bool existing,
                    RpcGate* gate);

  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  void OnJobChanged();
  void WriteNextLocked();

  const std::shared_ptr<BuildJob> job_;
  const bool existing_;
  RpcGate* const gate_;
  int token_ = -1;

  std::mutex mu_;
  v1::BuildMapEvent event_;
  bool writing_ = false;
  bool dirty_ = false;
  bool finished_ = false;
};

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_BUILD_WATCH_REACTOR_H_
