// CatchAll: an exception at an RPC boundary becomes a status with a message, never gRPC's
// empty UNIMPLEMENTED.
#include "server/guard.h"

#include <functional>
#include <new>
#include <stdexcept>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace foothold::server {
namespace {

using ::testing::HasSubstr;

absl::Status Guarded(const std::function<absl::Status()>& body) {
  return CatchAll("GetMap", body, [](const absl::Status& error) { return error; });
}

TEST(CatchAll, ExceptionsBecomeStatusesNamingTheRpc) {
  EXPECT_TRUE(Guarded([] { return absl::OkStatus(); }).ok());
  const absl::Status thrown =
      Guarded([]() -> absl::Status { throw std::runtime_error("vector::_M_range_check"); });
  EXPECT_EQ(thrown.code(), absl::StatusCode::kInternal);
  EXPECT_THAT(std::string(thrown.message()),
              HasSubstr("GetMap failed inside footholdd: vector::_M_range_check"));
  const absl::Status memory = Guarded([]() -> absl::Status { throw std::bad_alloc(); });
  EXPECT_EQ(memory.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(memory.message()), HasSubstr("out of memory"));
  const absl::Status odd = Guarded([]() -> absl::Status { throw 42; });
  EXPECT_EQ(odd.code(), absl::StatusCode::kInternal);
  const absl::Status longer =
      Guarded([]() -> absl::Status { throw std::runtime_error(std::string(1 << 20, 'x')); });
  EXPECT_LT(longer.message().size(), 700u);
}

}  // namespace
}  // namespace foothold::server
