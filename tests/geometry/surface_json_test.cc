#include "core/geometry/surface_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <string>

namespace foothold::geometry {
namespace {

using ::testing::HasSubstr;

std::string Doc(const std::string& loops, const std::string& extra = "") {
  return R"({"name":"s","loops":[)" + loops + "]" + extra + "}";
}

void ExpectError(const std::string& doc, const std::string& message_part) {
  absl::StatusOr<Surface> s = ParseSurfaceJson(doc);
  ASSERT_FALSE(s.ok()) << "accepted: " << doc;
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.status().message()), HasSubstr(message_part)) << doc;
}

constexpr char kBox[] = R"({"polygon":[[0,0],[10,0],[10,5],[0,5]],"free":"inside"})";

TEST(SurfaceJson, AcceptsTheThesisRoomWithDefaultsAndOverrides) {
  absl::StatusOr<Surface> s = ParseSurfaceJson(Doc(
      std::string(kBox) +
          R"(,{"circle":{"center":[5,2.5],"radius":1.5},"free":"outside","friction":0.2,"theta_max_deg":5})",
      R"(,"friction":0.6,"theta_max_deg":15)"));
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_DOUBLE_EQ(s->friction(0), 0.6);
  EXPECT_DOUBLE_EQ(s->friction(1), 0.2);
  EXPECT_DOUBLE_EQ(s->loops()[0].theta_max_deg, 15.0);
  EXPECT_DOUBLE_EQ(s->loops()[1].theta_max_deg, 5.0);
}

TEST(SurfaceJson, CanonicalFormIsStableAndOrderIndependent) {
  absl::StatusOr<Surface> ccw = ParseSurfaceJson(Doc(kBox));
  absl::StatusOr<Surface> cw =
      ParseSurfaceJson(Doc(R"({"polygon":[[0,0],[0,5],[10,5],[10,0]],"free":"inside"})"));
  ASSERT_TRUE(ccw.ok() && cw.ok());
  const std::string canonical = SurfaceToJson(*ccw);
  EXPECT_EQ(canonical, SurfaceToJson(*cw));
  absl::StatusOr<Surface> again = ParseSurfaceJson(canonical);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(SurfaceToJson(*again), canonical);
}

TEST(SurfaceJson, RejectsMalformedDocuments) {
  ExpectError("", "not valid JSON");
  ExpectError("{", "not valid JSON");
  // Where it breaks, and a word on the numbers people write that JSON cannot spell.
  ExpectError("{\n  \"name\": \"x\",\n  \"friction\": NaN}", "line 3, column");
  ExpectError("{\"name\": \"x\", \"friction\": NaN}", "NaN and Infinity are not JSON numbers");
  ExpectError("{\"name\": \"x\", \"friction\": Infinity}", "NaN and Infinity are not JSON numbers");
  ExpectError("[]", "must be a JSON object");
  // A key given twice is refused, not last-wins (the first value would vanish without a word),
  // at any depth; the same key in two objects is fine.
  ExpectError(R"({"name":"s","name":"t","loops":[)" + std::string(kBox) + "]}",
              "the key 'name' appears twice in one object");
  ExpectError(
      R"({"name":"s","loops":[{"polygon":[[0,0],[1,0],[1,1]],"free":"inside","free":"outside"}]})",
      "the key 'free' appears twice");
  ExpectError(R"({"loops":[]})", "name is missing");
  ExpectError(R"({"name":"s"})", "loops is missing");
  ExpectError(R"({"name":"s","loops":[]})", "loops must not be empty");
  ExpectError(R"({"name":"","loops":[)" + std::string(kBox) + "]}", "name must be");
  ExpectError(R"({"name":"a b","loops":[)" + std::string(kBox) + "]}", "name must be");
  ExpectError(Doc(kBox, R"(,"frction":1)"), "unknown field 'frction'");
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0],[1,1]]})"), "loops[0].free is missing");
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0],[1,1]],"free":"up"})"), "loops[0].free must be");
  ExpectError(Doc(R"({"free":"inside"})"), "exactly one of");
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0],"x"],"free":"inside"})"),
              "loops[0].polygon[2] must be a point");
  ExpectError(Doc(R"({"circle":{"center":[0,0]},"free":"inside"})"),
              "loops[0].circle.radius is missing");
  ExpectError(Doc(kBox, R"(,"friction":"high")"), "surface.friction must be a number");
}

TEST(SurfaceJson, RejectsBadGeometry) {
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0]],"free":"inside"})"), "at least 3 points");
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0],[1,0],[0,1]],"free":"inside"})"), "zero length");
  ExpectError(Doc(R"({"polygon":[[0,0],[1,0],[2,0]],"free":"inside"})"), "loops[0]");
  ExpectError(Doc(R"({"polygon":[[0,0],[2,2],[2,0],[0,2]],"free":"inside"})"), "self-intersecting");
  ExpectError(Doc(R"({"circle":{"center":[0,0],"radius":0},"free":"inside"})"),
              "radius must be positive");
  ExpectError(Doc(R"({"circle":{"center":[0,0],"radius":-1},"free":"inside"})"),
              "radius must be positive");
  ExpectError(Doc(R"({"circle":{"center":[0,0],"radius":1e400},"free":"inside"})"),
              "not valid JSON");
  ExpectError(Doc(R"({"polygon":[[0,0],[1e300,0],[1e300,1e300]],"free":"inside"})"),
              "farther than");
  ExpectError(Doc(kBox, R"(,"theta_max_deg":90)"), "theta_max_deg must be in [0, 90)");
  ExpectError(Doc(kBox, R"(,"friction":-0.1)"), "friction must be");
}

TEST(SurfaceJson, RejectsLoopsThatCrossOrTouch) {
  ExpectError(
      Doc(std::string(kBox) + R"(,{"circle":{"center":[1,1],"radius":1.5},"free":"outside"})"),
      "loops[0] and loops[1] cross or touch");
  ExpectError(
      Doc(std::string(kBox) + R"(,{"circle":{"center":[1,1],"radius":1},"free":"outside"})"),
      "cross or touch");
}

// The simplicity checks compare every pair of edges: a 20 000-vertex profile (340 kB of JSON)
// held a surfaces-add RPC for 16 s. At most 4 000 vertices, whose checks take a fraction of a
// second.
TEST(SurfaceJson, VerticesAreBoundedSoTheirChecksAreQuick) {
  auto zigzag = [](int n) {
    std::string points;
    for (int i = 0; i < n; ++i) {
      points += (i ? "," : "") + std::string("[") + std::to_string(0.01 * i) +
                (i % 2 ? ",0.001]" : ",0]");
    }
    return Doc(R"({"profile":[)" + points + "]}");
  };
  ExpectError(zigzag(4001), "the surface has 4001 vertices; at most 4000 are supported");
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<Surface> s = ParseSurfaceJson(zigzag(4000));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(s.ok()) << s.status();
  std::cout << "a 4000-vertex profile is checked in " << seconds << " s\n";
  EXPECT_LT(seconds, 5.0);  // loose: 0.9 s measured on the shared 2-core VM, under load
}

TEST(SurfaceJson, RejectsEmptyFreeSpace) {
  // An obstacle that swallows the room.
  ExpectError(
      Doc(std::string(kBox) + R"(,{"circle":{"center":[5,2.5],"radius":50},"free":"outside"})"),
      "does not border the free space");
  // Two rooms side by side share no free space.
  ExpectError(Doc(std::string(kBox) + R"(,{"polygon":[[20,0],[30,0],[30,5]],"free":"inside"})"),
              "does not border the free space");
  // An obstacle outside the room is not on the boundary of free space either.
  ExpectError(
      Doc(std::string(kBox) + R"(,{"circle":{"center":[50,2.5],"radius":1},"free":"outside"})"),
      "loops[1] does not border the free space: it lies outside the room loops[0]");
}

}  // namespace
}  // namespace foothold::geometry
