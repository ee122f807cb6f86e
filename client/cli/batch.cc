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
#include "gravity_output.h"
#include "output.h"
#include "recovery_output.h"
#include "recovery_query.h"
#include "text.h"
#include "text/json_text.h"
#include "text/quote.h"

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

// The reader: each line of `in` parsed and sent on the stream as it is read, or answered here
// when it is bad; in input order into `queue`, then the end. A line too long to find where the
// next starts stops the batch there.
void ReadAndSend(std::istream& in, const std::string& map, PlanBatchStream& stream, Queue& queue) {
  std::string line;
  std::size_t lineno = 0;
  bool stream_ok = true;
  for (LineRead read; (read = ReadLine(in, line, kMaxLineBytes)) != LineRead::kEnd;) {
    ++lineno;
    if (read == LineRead::kTooLong) {
      // Where the next line starts is unknown without reading on (/dev/zero never ends).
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
    } else if (stream_ok && stream.Send(item)) {
      p.sent = true;
    } else {
      stream_ok = false;
      p.error = "not sent: the batch stream to the server is closed";
    }
    queue.Push(std::move(p));
  }
  stream.CloseSend();
  Pending end;
  end.end = true;
  queue.Push(std::move(end));
}

// The plan's JSON fields into `out`; false, with `error` set, when the answer is no plan.
bool PlanFields(const v1::PlanBatchResult& result, ordered& out) {
  if (result.has_error()) {
    out["error"] = result.error().message();
    return false;
  }
  json plan;
  if (result.plan().has_kstep()) {
    plan = KStepPlanJson(result.plan().kstep());
  } else if (result.plan().has_kstep_gravity()) {
    plan = GravityPlanJson(result.plan().kstep_gravity());
  } else if (result.plan().has_recovery()) {
    plan = RecoveryPlanJson(result.plan().recovery());
  } else {
    out["error"] = "the server answered with another plan kind";
    return false;
  }
  for (const auto& [key, value] : plan.items()) out[key] = value;
  return true;
}

// The writer: one output line per input line, in order (the server's answer for a sent line,
// the local error for a bad one). Returns how many lines got no plan.
int AnswerInOrder(PlanBatchStream& stream, Queue& queue) {
  int bad = 0;
  bool stream_broken = false;
  for (Pending p = queue.Pop(); !p.end; p = queue.Pop()) {
    ordered out;
    out["id"] = p.id;
    v1::PlanBatchResult result;
    if (!p.sent) {
      out["error"] = p.error;
      ++bad;
    } else if (stream_broken || !stream.Receive(&result)) {
      stream_broken = true;
      out["error"] = "no answer: the batch stream to the server ended early";
      ++bad;
    } else if (!PlanFields(result, out)) {
      ++bad;
    }
    PrintLine(out);
  }
  return bad;
}

}  // namespace

int PlanBatch(Context& ctx, const Args& args) {
  absl::Status known = args.CheckKnown(
      {"server", "json", "timeout", "help", "token", "tls-ca", "load-balancing", "map"});
  if (!known.ok() || args.positionals().size() > 1 || !args.Has("map")) {
    return UsageError(
        known.ok() ? absl::InvalidArgumentError("usage: foothold plan-batch --map NAME [FILE|-]")
                   : known);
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
  std::thread reader([&] { ReadAndSend(in, map, *stream, queue); });
  const int bad = AnswerInOrder(*stream, queue);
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
