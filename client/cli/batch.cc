// foothold plan-batch: JSON lines in, JSON lines out, in order. A line with "direction" is a
// K-step query, one without a recovery query (recovery_query.h). Good lines are streamed to
// the server as they are read (one bidirectional stream); bad lines are answered locally
// with {"id":..,"error":".."} in their place, and make the exit code 1.
#include <condition_variable>
#include <cmath>
#include <deque>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "gravity_output.h"
#include "commands.h"
#include "json_text.h"
#include "output.h"
#include "recovery_output.h"
#include "recovery_query.h"
#include "text.h"

namespace foothold::cli {
namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

constexpr std::size_t kMaxLineBytes = 1 << 20;

// One input line, in input order: either sent to the server or already answered.
struct Pending {
  json id;            // echoed as given (null when absent)
  bool sent = false;  // false: `error` is the answer
  std::string error;
  bool end = false;   // no more lines
};

absl::StatusOr<double> Component(const json& arr, std::size_t i, const std::string& field) {
  if (!arr[i].is_number()) return absl::InvalidArgumentError(field + " must be [x, y] numbers");
  const double v = arr[i].get<double>();
  if (!std::isfinite(v)) return absl::InvalidArgumentError(field + " must be finite");
  return v;
}

absl::Status ParseVec(const json& doc, const std::string& field, v1::Vec2* out) {
  if (!doc.contains(field)) return absl::InvalidArgumentError(field + " is missing");
  const json& arr = doc[field];
  if (!arr.is_array() || arr.size() != 2) {
    return absl::InvalidArgumentError(field + " must be [x, y], got " + arr.dump().substr(0, 60));
  }
  absl::StatusOr<double> x = Component(arr, 0, field);
  if (!x.ok()) return x.status();
  absl::StatusOr<double> y = Component(arr, 1, field);
  if (!y.ok()) return y.status();
  out->set_x(*x);
  out->set_y(*y);
  return absl::OkStatus();
}

// Parses a line into an item; `id` is set as soon as it is known (also for errors).
absl::Status ParseLine(const std::string& line, const std::string& map, std::size_t lineno,
                       v1::PlanBatchItem* item, json* id) {
  if (line.size() > kMaxLineBytes) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) + " is longer than 1 MiB");
  }
  absl::StatusOr<json> parsed = ParseJsonText(line);
  if (!parsed.ok()) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) + " is " + std::string(parsed.status().message()));
  }
  const json doc = *std::move(parsed);
  if (!doc.is_object()) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) + " is not a JSON object");
  }
  if (doc.contains("id")) *id = doc["id"];
  if (!doc.contains("id") || !(id->is_string() || id->is_number_integer())) {
    return absl::InvalidArgumentError("line " + std::to_string(lineno) +
                                      (doc.contains("id") ? ": id must be a string or an integer"
                                                          : ": no id (give \"id\": a string or an integer)"));
  }
  item->set_id(id->is_string() ? id->get<std::string>() : id->dump());
  item->mutable_request()->set_map(map);
  // A recovery query has no direction (its start is a named pose or a configuration, which
  // has more than two numbers: a two-number start is a K-step point missing its direction).
  const bool kstep_start = doc.contains("start") && doc["start"].is_array() && doc["start"].size() == 2;
  if (doc.contains("velocity")) {  // a kstep-gravity query
    for (const auto& [key, value] : doc.items()) {
      if (key != "id" && key != "start" && key != "velocity") {
        return absl::InvalidArgumentError("unknown field '" + key.substr(0, 40) +
                                          "' (expected id, start, velocity)");
      }
    }
    v1::KStepGravityQuery* q = item->mutable_request()->mutable_kstep_gravity();
    absl::Status s = ParseVec(doc, "start", q->mutable_start());
    if (s.ok()) s = ParseVec(doc, "velocity", q->mutable_velocity());
    return s;
  }
  if (!doc.contains("direction") && !kstep_start) {
    return RecoveryQueryFromJson(doc, item->mutable_request()->mutable_recovery());
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "id" && key != "start" && key != "direction") {
      return absl::InvalidArgumentError("unknown field '" + key.substr(0, 40) +
                                        "' (expected id, start, direction)");
    }
  }
  v1::KStepQuery* q = item->mutable_request()->mutable_kstep();
  absl::Status s = ParseVec(doc, "start", q->mutable_start());
  if (s.ok()) s = ParseVec(doc, "direction", q->mutable_direction());
  return s;
}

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
  absl::Status known = args.CheckKnown({"server", "json", "timeout", "help", "token", "tls-ca", "map"});
  if (!known.ok() || args.positionals().size() > 1 || !args.Has("map")) {
    std::cerr << "foothold: " << (known.ok() ? "usage: foothold plan-batch --map NAME [FILE|-]"
                                             : std::string(known.message()))
              << "\n";
    return kUsage;
  }
  const std::string path = args.positionals().empty() ? "-" : args.positionals()[0];
  std::ifstream file;
  if (path != "-") {
    if (absl::Status readable = CheckInputFile(path); !readable.ok()) return ReportError(readable);
    file.open(path);
    if (!file) return ReportError(absl::NotFoundError("cannot read " + path));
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
    while (std::getline(in, line)) {
      ++lineno;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
      Pending p;
      v1::PlanBatchItem item;
      absl::Status parsed = IsUtf8(line) ? ParseLine(line, map, lineno, &item, &p.id)
                                         : absl::InvalidArgumentError(
                                               "line " + std::to_string(lineno) + " is not valid UTF-8 text");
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
