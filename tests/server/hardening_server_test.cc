// Issue 15 through the client library against a real footholdd: what the CLI cannot send (raw
// bytes, invalid UTF-8, streams held open) and what a stored blob can do to the daemon.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <signal.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "core/common/byte_io.h"
#include "foothold/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "scrape.h"
#include "testing/process.h"

namespace foothold {
namespace {

using testing::Daemon;
using ::testing::HasSubstr;
using testing::TempDir;

std::unique_ptr<Client> Connect(const Daemon& d) {
  absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(d.address());
  EXPECT_TRUE(c.ok()) << c.status();
  return *std::move(c);
}

v1::BuildMapRequest Room(const std::string& name) {
  v1::BuildMapRequest r;
  r.set_name(name);
  r.set_surface("thesis-room");
  v1::KStepParams* p = r.mutable_spec()->mutable_kstep();
  p->set_ds(0.25);
  p->mutable_goal()->mutable_center()->set_x(8.5);
  p->mutable_goal()->mutable_center()->set_y(1.0);
  p->mutable_goal()->set_radius(0.5);
  return r;
}

v1::PlanBatchItem Item(const std::string& id) {
  v1::PlanBatchItem item;
  item.set_id(id);
  item.mutable_request()->set_map("room");
  item.mutable_request()->mutable_kstep()->mutable_start()->set_x(1);
  item.mutable_request()->mutable_kstep()->mutable_start()->set_y(1);
  item.mutable_request()->mutable_kstep()->mutable_direction()->set_x(1);
  item.mutable_request()->mutable_kstep()->mutable_direction()->set_y(0.3);
  return item;
}

// Defect 7: an open plan-batch stream held shutdown for the whole grace period (here 10 s) and
// then ended with gRPC's generic UNAVAILABLE. Now an idle one ends after the linger (2 s) with
// the daemon's own status.
TEST(HardeningServer, AnOpenBatchStreamEndsAtShutdownWithTheDaemonsStatus) {
  TempDir dir("harden-batch");
  Daemon d(dir.File("foothold.db"), dir.path().string(), {"--grace-seconds", "10"});
  auto c = Connect(d);
  ASSERT_TRUE(c->AddSurface(testing::ThesisRoomJson()).ok());
  ASSERT_TRUE(c->BuildMap(Room("room")).ok());
  std::unique_ptr<PlanBatchStream> stream = c->OpenPlanBatch();
  ASSERT_TRUE(stream->Send(Item("a")));
  v1::PlanBatchResult result;
  ASSERT_TRUE(stream->Receive(&result));
  EXPECT_TRUE(result.plan().has_kstep());
  // The stream stays open and idle: SIGTERM.
  const auto t0 = std::chrono::steady_clock::now();
  std::thread stop([&] { EXPECT_EQ(d.Stop(SIGTERM, std::chrono::seconds(20)), 0); });
  EXPECT_FALSE(stream->Receive(&result));
  const absl::Status finished = stream->Finish();
  stop.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "an idle batch stream: the daemon exited " << took * 1e3 << " ms after SIGTERM ("
            << finished << ")\n";
  EXPECT_LT(took, 3.0);
  EXPECT_EQ(finished.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(finished.message()), HasSubstr("footholdd is shutting down"));
}

// A stream that keeps planning is served through the grace period, then ended with the
// daemon's status, not gRPC's.
TEST(HardeningServer, ABusyBatchStreamIsServedThroughTheGracePeriod) {
  TempDir dir("harden-batch-busy");
  Daemon d(dir.File("foothold.db"), dir.path().string(), {"--grace-seconds", "1"});
  auto c = Connect(d);
  ASSERT_TRUE(c->AddSurface(testing::ThesisRoomJson()).ok());
  ASSERT_TRUE(c->BuildMap(Room("room")).ok());
  std::unique_ptr<PlanBatchStream> stream = c->OpenPlanBatch();
  // The stream is open on the daemon before SIGTERM (else it races the shutdown and is
  // refused UNAVAILABLE at once, as any new call is then): one item answered first.
  v1::PlanBatchResult result;
  ASSERT_TRUE(stream->Send(Item("first")) && stream->Receive(&result));
  const auto t0 = std::chrono::steady_clock::now();
  std::thread stop([&] { EXPECT_EQ(d.Stop(SIGTERM, std::chrono::seconds(20)), 0); });
  int answered = 0;
  for (int i = 0; i < 1000 && stream->Send(Item(std::to_string(i))) && stream->Receive(&result);
       ++i) {
    EXPECT_TRUE(result.has_plan());
    ++answered;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const absl::Status finished = stream->Finish();
  stop.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "a busy batch stream: " << answered << " items answered, ended after " << took * 1e3
            << " ms (" << finished << ")\n";
  EXPECT_GT(answered, 10);
  EXPECT_LT(took, 2.0);
  EXPECT_EQ(finished.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(finished.message()), HasSubstr("footholdd is shutting down"));
}

double RssMiB(pid_t pid) {
  const std::string status = testing::ReadFile("/proc/" + std::to_string(pid) + "/status");
  const std::size_t at = status.find("VmRSS:");
  return at == std::string::npos ? 0.0 : std::stod(status.substr(at + 6)) / 1024.0;
}

// "Smaller" item of issue 15: `--cache-mb 16` over 12 maps plateaued at 128 MB RSS. The cache
// charges maps what they occupy (tests/pim/memory_test.cc) and freed heap goes back to the
// system, so RSS stays within the idle daemon + the cache budget + the documented slack
// (docs/hardening.md "Disk full and memory": three times the largest map and 8 MiB).
TEST(HardeningServer, RssStaysWithinTheCacheBudgetPlusTheBaseline) {
  TempDir dir("harden-rss");
  Daemon d(dir.File("foothold.db"), dir.path().string(), {"--cache-mb", "16"});
  auto c = Connect(d);
  // Idle is where the started daemon settles (its threads up, the page reserve filled): on a
  // loaded machine 300 ms after start it had 8 MiB still to come, and the bound came out short.
  double idle = RssMiB(d.pid());
  for (int i = 0; i < 30; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double now = RssMiB(d.pid());
    const bool settled = std::abs(now - idle) < 0.25;
    idle = now;
    if (settled) break;
  }
  double largest = 0.0;
  for (int seed = 1; seed <= 8; ++seed) {
    v1::BuildMapRequest r;
    r.set_name("m" + std::to_string(seed));
    r.set_surface("flat");
    r.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
    r.mutable_spec()->mutable_recovery()->set_lattice_step(1.0);
    r.mutable_spec()->mutable_recovery()->set_seed(seed);
    ASSERT_TRUE(c->BuildMap(r).ok()) << seed;
  }
  for (int round = 0; round < 3; ++round) {
    for (int seed = 1; seed <= 8; ++seed) {
      v1::PlanRequest plan;
      plan.set_map("m" + std::to_string(seed));
      plan.mutable_recovery()->set_start_named("prone");
      ASSERT_TRUE(c->Plan(plan).ok());
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the trim follows the last load
  const double rss = RssMiB(d.pid());
  // The maps' own size, as the daemon logged it.
  const std::string log = d.log();
  for (std::size_t at = log.find(" bytes in memory"); at != std::string::npos;
       at = log.find(" bytes in memory", at + 1)) {
    const std::size_t from = log.rfind(' ', at - 1) + 1;
    largest = std::max(largest, std::stod(log.substr(from, at - from)) / 1048576.0);
  }
  const double bound = idle + 16.0 + 3 * largest + 8.0;
  std::cout << "RSS " << rss << " MiB after 8 maps of up to " << largest << " MiB through a "
            << "16 MiB cache; idle " << idle << " MiB; bound " << bound << " MiB\n";
  EXPECT_GT(largest, 2.0);
  EXPECT_LT(rss, bound);
}

// One raw unary call: `request` as bytes, the status that comes back.
grpc::Status RawCall(const Daemon& d, const std::string& method, const std::string& request) {
  auto channel = grpc::CreateChannel(d.address(), grpc::InsecureChannelCredentials());
  grpc::GenericStub stub(channel);
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::Slice slice(request);
  grpc::ByteBuffer in(&slice, 1), out;
  grpc::Status status;
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  stub.UnaryCall(&ctx, method, grpc::StubOptions(), &in, &out, [&](grpc::Status s) {
    std::lock_guard<std::mutex> lock(mu);
    status = s;
    done = true;
    cv.notify_one();
  });
  std::unique_lock<std::mutex> lock(mu);
  cv.wait(lock, [&] { return done; });
  return status;
}

// Defect 8 (the request half): a proto string that is not UTF-8 came back UNIMPLEMENTED with
// an empty message. Now INVALID_ARGUMENT naming the method, and the daemon serves on.
TEST(HardeningServer, ARequestThatDoesNotDecodeIsInvalidArgument) {
  TempDir dir("harden-utf8");
  Daemon d(dir.File("foothold.db"), dir.path().string());
  const std::string json = "{\"name\": \"\xff\xfe\"}";
  std::string bytes = {0x0a, static_cast<char>(json.size())};  // field 1 (json), length-delimited
  bytes += json;
  const grpc::Status s = RawCall(d, "/foothold.v1.Registry/AddSurface", bytes);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(),
              HasSubstr("/foothold.v1.Registry/AddSurface: the request is not a valid message"));
  const grpc::Status garbage =
      RawCall(d, "/foothold.v1.Maps/GetMap", std::string("\xff\xff\xff\xff", 4));
  EXPECT_EQ(garbage.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << garbage.error_message();
  EXPECT_TRUE(Connect(d)->Health().ok());
}

// With metrics on, the plan interceptor joins the undecodable-request one instead of replacing
// it (a second SetInterceptorCreators call replaced the first: UNIMPLEMENTED came back).
TEST(HardeningServer, ARequestThatDoesNotDecodeIsInvalidArgumentWithMetricsOn) {
  TempDir dir("harden-utf8-metrics");
  const std::string metrics = "127.0.0.1:" + std::to_string(testing::FreePort());
  Daemon d(dir.File("foothold.db"), dir.path().string(), {"--metrics-listen", metrics});
  const grpc::Status garbage =
      RawCall(d, "/foothold.v1.Maps/GetMap", std::string("\xff\xff\xff\xff", 4));
  EXPECT_EQ(garbage.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << garbage.error_message();
  EXPECT_THAT(garbage.error_message(), HasSubstr("the request is not a valid message"));
}

// Rewrites the stored blob of map `name` in `db` with `edit` applied, its checksum made right.
void TamperWithBlob(const std::string& db, const std::string& name,
                    const std::function<void(std::string&)>& edit) {
  sqlite3* conn = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &conn), SQLITE_OK);
  auto query = [&](const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(conn, sql.c_str(), -1, &st, nullptr), SQLITE_OK)
        << sqlite3_errmsg(conn);
    return st;
  };
  sqlite3_stmt* read = query(
      "SELECT b.data FROM map_blobs b JOIN maps m ON m.id = b.map_id WHERE m.name = ?1 ORDER BY "
      "b.seq");
  sqlite3_bind_text(read, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  std::string blob;
  while (sqlite3_step(read) == SQLITE_ROW) {
    blob.append(static_cast<const char*>(sqlite3_column_blob(read, 0)),
                sqlite3_column_bytes(read, 0));
  }
  sqlite3_finalize(read);
  ASSERT_GT(blob.size(), 8u);
  edit(blob);
  ByteWriter sum;
  sum.U64(Fnv1a64(std::string_view(blob).substr(0, blob.size() - 8)));
  blob.replace(blob.size() - 8, 8, sum.bytes());
  sqlite3_stmt* drop =
      query("DELETE FROM map_blobs WHERE map_id = (SELECT id FROM maps WHERE name = ?1)");
  sqlite3_bind_text(drop, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(drop), SQLITE_DONE);
  sqlite3_finalize(drop);
  sqlite3_stmt* put =
      query("INSERT INTO map_blobs (map_id, seq, data) SELECT id, 0, ?2 FROM maps WHERE name = ?1");
  sqlite3_bind_text(put, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(put, 2, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(put), SQLITE_DONE);
  sqlite3_finalize(put);
  sqlite3_close(conn);
}

// Where the first vertex's contact state sits in a recovery map's bytes (core/pim/README.md).
std::size_t FirstVertexState(const std::string& blob) {
  const int version = static_cast<unsigned char>(blob[5]);
  ByteReader r(std::string_view(blob).substr(6));
  uint32_t n = 0;
  std::string_view skip;
  r.U32(n);
  r.Raw(n, skip);
  r.U32(n);
  r.Raw(n, skip);
  r.U32(n);  // build limits
  // limits, step, resolution, invariant, seed, stability margin (format 2), the robot's
  // fingerprint (format 3), dofs, count
  r.Raw(8 * n + 8 + 8 + 1 + 8 + 8 + (version >= 3 ? 8 : 0) + 4 + 4, skip);
  return 6 + r.position();
}

// Defect 8 (the blob half): a stored map that passes its checksum but lies crashed the reader
// (std::bad_alloc in the state index) and came back UNIMPLEMENTED. Now DATA_LOSS naming the
// map, every time, and the daemon serves on.
TEST(HardeningServer, AnInconsistentStoredMapIsDataLossNamingIt) {
  TempDir dir("harden-blob");
  const std::string db = dir.File("foothold.db");
  {
    Daemon d(db, dir.path().string());
    auto c = Connect(d);
    v1::BuildMapRequest r;
    r.set_name("getup");
    r.set_surface("flat");
    r.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
    r.mutable_spec()->mutable_recovery()->set_lattice_step(0.4);
    ASSERT_TRUE(c->BuildMap(r).ok());
    EXPECT_EQ(d.Stop(SIGTERM), 0);
  }
  TamperWithBlob(db, "getup", [](std::string& blob) {
    const std::size_t at = FirstVertexState(blob);
    for (int b = 0; b < 4; ++b) blob[at + b] = '\xff';
  });
  Daemon d(db, dir.path().string());
  auto c = Connect(d);
  v1::PlanRequest plan;
  plan.set_map("getup");
  plan.mutable_recovery()->set_start_named("prone");
  for (int attempt = 0; attempt < 2; ++attempt) {
    absl::StatusOr<v1::PlanResponse> answer = c->Plan(plan);
    EXPECT_EQ(answer.status().code(), absl::StatusCode::kDataLoss) << answer.status();
    EXPECT_THAT(std::string(answer.status().message()),
                HasSubstr("stored map 'getup' does not load"));
    EXPECT_THAT(std::string(answer.status().message()), HasSubstr("contact state"));
  }
  EXPECT_TRUE(c->Health().ok());
}

// footholdd twice on a small tmpfs of its own (a user and mount namespace: no root needed),
// controlled through files in `out`: each run waits for out/stop-N, and between the two the
// rest of the filesystem is filled. The database is copied to out/copy at the end.
constexpr char kFullDiskScript[] = R"(set -u
mnt=$1; out=$2; daemon=$3
mount -t tmpfs -o size=$4 tmpfs "$mnt" || exit 97
run() {
  "$daemon" --db "$mnt/f.db" --listen 127.0.0.1:0 --port-file "$out/port-$1" --grace-seconds 2 \
    2> "$out/log-$1" &
  pid=$!
  while [ ! -e "$out/stop-$1" ]; do sleep 0.02; done
  kill -TERM $pid; wait $pid; echo $? > "$out/exit-$1"
}
run 1
for bs in 64k 4k 512 1; do dd if=/dev/zero of="$mnt/filler-$bs" bs=$bs 2> /dev/null; done
df -k "$mnt" > "$out/df"; ls -la "$mnt" >> "$out/df"
run 2
mkdir -p "$out/copy" && cp "$mnt"/f.db* "$out/copy/"
echo done > "$out/finished"
)";

std::string WaitForFile(const std::string& path,
                        std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    std::string text = testing::ReadFile(path);
    if (!text.empty()) {
      while (!text.empty() && text.back() == '\n') text.pop_back();
      return text;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ADD_FAILURE() << "no " << path << " after " << limit.count() << " s";
  return "";
}

std::unique_ptr<Client> ConnectTo(const std::string& address) {
  ClientOptions options;
  options.timeout = std::chrono::seconds(60);
  absl::StatusOr<std::unique_ptr<Client>> c = Client::Connect(address, options);
  EXPECT_TRUE(c.ok()) << c.status();
  return *std::move(c);
}

v1::BuildMapRequest Coarse(int seed) {
  v1::BuildMapRequest r;
  r.set_name("m" + std::to_string(seed));
  r.set_surface("flat");
  r.mutable_spec()->mutable_recovery()->set_robot("skeleton5");
  r.mutable_spec()->mutable_recovery()->set_lattice_step(1.0);  // 2.5 MB stored
  r.mutable_spec()->mutable_recovery()->set_seed(seed);
  return r;
}

// Defect 6: once the disk was full, `maps delete` failed too ("database or disk is full").
// On a real filesystem (a 32 MiB tmpfs): three maps are built, the daemon stops, the disk is
// filled to the last byte, and the daemon starts again (it spends its reserve to open),
// deletes a map, records the failure of a build that finds no room (nothing of it stays), and
// deletes the rest.
TEST(HardeningServer, DeletingWorksOnAFullDisk) {
  if (testing::Run({"/usr/bin/unshare", "-r", "-m", "true"}).exit_code != 0) {
    GTEST_SKIP() << "unshare -r -m is not permitted here: no private tmpfs to fill";
  }
  TempDir dir("harden-full");
  const std::string mnt = dir.File("mnt"), out = dir.File("out");
  std::filesystem::create_directories(mnt);
  std::filesystem::create_directories(out);
  testing::WriteFile(dir.File("full.sh"), kFullDiskScript);
  std::thread wrapper([&] {
    testing::RunResult r = testing::Run({"/usr/bin/unshare", "-r", "-m", "/bin/sh",
                                         dir.File("full.sh"), mnt, out, FOOTHOLDD_PATH, "32m"},
                                        "", {}, std::chrono::minutes(5));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  });
  // Whatever fails below, the wrapper is told to finish and is joined.
  struct Finally {
    std::function<void()> run;
    ~Finally() { run(); }
  };
  Finally join{[&] {
    testing::WriteFile(out + "/stop-1", "");
    testing::WriteFile(out + "/stop-2", "");
    if (wrapper.joinable()) wrapper.join();
  }};
  {
    auto c = ConnectTo(WaitForFile(out + "/port-1"));
    for (int seed = 1; seed <= 3; ++seed) EXPECT_TRUE(c->BuildMap(Coarse(seed)).ok()) << seed;
    testing::WriteFile(out + "/stop-1", "");
  }
  {
    auto c = ConnectTo(WaitForFile(out + "/port-2"));
    std::cout << testing::ReadFile(out + "/df");
    const absl::Status deleted = c->DeleteMap("m1");
    EXPECT_TRUE(deleted.ok()) << deleted << "\n" << testing::ReadFile(out + "/log-2");
    // A build finds no room: refused before a record, or recorded failed; never half there.
    const absl::Status full = c->BuildMap(Coarse(4)).status();
    std::cout << "a build on the full disk: " << full << "\n";
    EXPECT_EQ(full.code(), absl::StatusCode::kResourceExhausted) << full;
    absl::StatusOr<v1::MapRecord> failed = c->GetMap("m4");
    if (failed.ok()) {
      EXPECT_EQ(failed->state(), v1::MAP_STATE_FAILED) << failed->ShortDebugString();
    }
    for (const char* name : {"m2", "m3"}) {
      const absl::Status more = c->DeleteMap(name);
      EXPECT_TRUE(more.ok()) << name << ": " << more << "\n" << testing::ReadFile(out + "/log-2");
    }
    EXPECT_TRUE(c->Health().ok());
    testing::WriteFile(out + "/stop-2", "");
  }
  WaitForFile(out + "/finished", std::chrono::seconds(30));
  join.run();
  EXPECT_EQ(testing::ReadFile(out + "/exit-1"), "0\n") << testing::ReadFile(out + "/log-1");
  EXPECT_EQ(testing::ReadFile(out + "/exit-2"), "0\n") << testing::ReadFile(out + "/log-2");
  // No half map: integrity, and blob rows only for ready maps.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((out + "/copy/f.db").c_str(), &db), SQLITE_OK);
  auto text = [&](const char* sql) {
    sqlite3_stmt* st = nullptr;
    std::string value;
    if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW) {
      value = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    }
    sqlite3_finalize(st);
    return value;
  };
  EXPECT_EQ(text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(text("SELECT COUNT(*) FROM map_blobs WHERE map_id NOT IN (SELECT id FROM maps WHERE "
                 "state = 'ready')"),
            "0");
  EXPECT_EQ(text("SELECT COUNT(*) FROM maps WHERE state = 'building'"), "0");
  sqlite3_close(db);
}

}  // namespace
}  // namespace foothold
