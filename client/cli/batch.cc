// foothold plan-batch: JSON lines in, JSON lines out, in order. A line with "direction" is a
// K-step query, one without a recovery query (recovery_query.h). Good lines are streamed to
// the server as they are read (one bidirectional stream); bad lines are answered locally
// with {"id":..,"error":".."} in their place, and make the exit code 1.
#include <cmath>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "batch_line.h"
#include "commands.h"
#include "core/common/quote.h"
#include "gravity_output.h"
#include "json_text.h"
#include "output.h"
#include "recovery_output.h"
#include "recovery_query.h"
#include "text.h"

namespace foothold::cli {
namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

// One input line, in input order: either sent to the server or already answered.
struct Pending {
  json id;            // echoed as given (null when absent)
  bool sent = false;  // false: `error` is the answer
  std::string error;
  bool end = false;  // no more lines
};

class Queue {
 public:
  void Push(Pending p) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      items_.push_back(std::move(p));
    }
    cv_.notify_one();
  }
  Pending Pop() {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return !items_.empty(); });
    Pending p = std::move(items_.front());
    items_.pop_front();
    return p;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Pending> items_;
};

void PrintLine(const ordered& j) { std::cout << j.dump() << "\n"; }

}  // namespace

int PlanBatch(Context& ctx, const Args& args) {
  absl::Status known =
      args.CheckKnown({"server", "json", "timeout", "help", "token", "tls-ca", "map"});
  if (!known.ok() || args.positionals().size() > 1 || !args.Has("map")) {
    std::cerr << "foothold: "
              << (known.ok() ? "usage: foothold plan-batch --map NAME [FILE|-]"
                             : std::string(known.message()))
              << "\n";
    return kUsage;
  }
  const std::string path = args.positionals().empty() ? "-" : args.positionals()[0];
  std::ifstream file;
  if (path != "-") {
    if (absl::Status readable = CheckInputFile(path); !readable.ok()) return ReportError(readable);
    file.open(path);
    if (!file) return ReportError(absl::NotFoundError("cannot read " + QuotePath(path)));
  }
  std::istream& in = path == "-" ? std::cin : file;
  const std::string map = *args.Get("map");
  // One line for a map that is not there, not one per input line.
  if (absl::StatusOr<v1::MapRecord> record = ctx.client->GetMap(map); !record.ok()) {
    return ReportError(record.status());
  }

  std::unique_ptr<PlanBatchStream> stream = ctx.client->OpenPlanBatch();
  Queue queue;
  std::thread reader([&] {
    std::string line;
    std::size_t lineno = 0;
    bool stream_ok = true;
    for (LineRead read; (read = ReadLine(in, line, kMaxLineBytes)) != LineRead::kEnd;) {
      ++lineno;
      if (read == LineRead::kTooLong) {
        // Where the next line starts is unknown without reading on (/dev/zero never ends):
        // this line is answered and the batch stops here.
        Pending p;
        p.error = "line " + std::to_string(lineno) +
                  " is longer than 1 MiB; the rest of the input is not read";
        queue.Push(std::move(p));
        break;
      }
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
      Pending p;
      v1::PlanBatchItem item;
      absl::Status parsed = IsUtf8(line)
                                ? ParseBatchLine(line, map, lineno, &item, &p.id)
                                : absl::InvalidArgumentError("line " + std::to_string(lineno) +
                                                             " is not valid UTF-8 text");
      if (!parsed.ok()) {
        p.error = std::string(parsed.message());
      } else if (stream_ok && stream->Send(item)) {
        p.sent = true;
      } else {
        stream_ok = false;
        p.error = "not sent: the batch stream to the server is closed";
      }
      queue.Push(std::move(p));
    }
    stream->CloseSend();
    Pending end;
    end.end = true;
    queue.Push(std::move(end));
  });

  int bad = 0;
  bool stream_broken = false;
  while (true) {
    Pending p = queue.Pop();
    if (p.end) break;
    ordered out;
    out["id"] = p.id;
    v1::PlanBatchResult result;
    if (!p.sent) {
      out["error"] = p.error;
      ++bad;
    } else if (stream_broken || !stream->Receive(&result)) {
      stream_broken = true;
      out["error"] = "no answer: the batch stream to the server ended early";
      ++bad;
    } else if (result.has_error()) {
      out["error"] = result.error().message();
      ++bad;
    } else if (result.plan().has_kstep()) {
      const json plan = KStepPlanJson(result.plan().kstep());
      for (const auto& [key, value] : plan.items()) out[key] = value;
    } else if (result.plan().has_kstep_gravity()) {
      const json plan = GravityPlanJson(result.plan().kstep_gravity());
      for (const auto& [key, value] : plan.items()) out[key] = value;
    } else if (result.plan().has_recovery()) {
      const json plan = RecoveryPlanJson(result.plan().recovery());
      for (const auto& [key, value] : plan.items()) out[key] = value;
    } else {
      out["error"] = "the server answered with another plan kind";
      ++bad;
    }
    PrintLine(out);
  }
  reader.join();
  std::cout.flush();
  absl::Status finished = stream->Finish();
  if (!finished.ok()) return ReportError(finished);
  if (bad > 0) {
    std::cerr << "foothold: " << bad << " line" << (bad == 1 ? "" : "s")
              << " could not be answered (see their \"error\")\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace foothold::cli
