#include "core/robot/urdf_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace foothold::robot {
namespace {

using ::testing::HasSubstr;

std::string LinkXml(const std::string& name, double mass, double com_z = 0.25) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"0 0 " + std::to_string(com_z) +
         "\"/><mass value=\"" + std::to_string(mass) +
         "\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0\"/></inertial>"
         "</link>";
}

std::string JointXml(const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& axis = "0 -1 0", const std::string& type = "revolute",
                     const std::string& origin = "0 0 0.5") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + origin + "\"/><axis xyz=\"" + axis +
         "\"/><limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"1\"/></joint>";
}

std::string Robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

const char kContacts[] = R"({"contacts": [{"name": "tip", "link": "b", "position": [0, 0.5]}]})";

std::string Error(const std::string& urdf, const std::string& contacts = kContacts) {
  auto m = ParseRobot(urdf, contacts);
  EXPECT_FALSE(m.ok());
  return m.ok() ? "" : std::string(m.status().message());
}

TEST(UrdfImport, ParsesAPlanarChain) {
  auto m =
      ParseRobot(Robot(LinkXml("a", 1) + LinkXml("b", 2) + JointXml("j", "a", "b")), kContacts);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->num_joints(), 1);
  EXPECT_DOUBLE_EQ(m->joints()[0].torque_limit, 50);
  EXPECT_DOUBLE_EQ(m->joints()[0].direction, 1.0);
  EXPECT_DOUBLE_EQ(m->joints()[0].origin.y(), 0.5);
  EXPECT_DOUBLE_EQ(m->links()[1].mass, 2.0);
  EXPECT_DOUBLE_EQ(m->default_friction(), 0.6);
  EXPECT_EQ(m->contacts()[0].link, 1);
}

TEST(UrdfImport, AxisPlusYTurnsClockwise) {
  auto m = ParseRobot(Robot(LinkXml("a", 1) + LinkXml("b", 2) + JointXml("j", "a", "b", "0 1 0")),
                      kContacts);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_DOUBLE_EQ(m->joints()[0].direction, -1.0);
}

TEST(UrdfImport, OriginPitchBecomesPlanarOffset) {
  std::string j =
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<origin xyz=\"0 0 0.5\" rpy=\"0 0.3 0\"/><axis xyz=\"0 -1 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"1\"/></joint>";
  auto m = ParseRobot(Robot(LinkXml("a", 1) + LinkXml("b", 2) + j), kContacts);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_NEAR(m->joints()[0].offset, -0.3, 1e-12);
  std::string rolled = j;
  rolled.replace(rolled.find("0 0.3 0"), 7, "0.2 0 0");
  EXPECT_THAT(Error(Robot(LinkXml("a", 1) + LinkXml("b", 2) + rolled)),
              HasSubstr("rotated out of the x-z plane"));
}

TEST(UrdfImport, FixedJointsAreMerged) {
  // b (2 kg, centre at 0.25) carries a fixed 1 kg tip 0.5 up: the merged link has 3 kg.
  std::string fixed =
      "<joint name=\"f\" type=\"fixed\"><parent link=\"b\"/><child link=\"tip\"/>"
      "<origin xyz=\"0 0 0.5\"/></joint>";
  auto m = ParseRobot(Robot(LinkXml("a", 1) + LinkXml("b", 2) + LinkXml("tip", 1, 0.0) +
                            JointXml("j", "a", "b") + fixed),
                      R"({"contacts": [{"name": "end", "link": "tip", "position": [0.1, 0]}]})");
  ASSERT_TRUE(m.ok()) << m.status();
  ASSERT_EQ(m->num_links(), 2);
  EXPECT_DOUBLE_EQ(m->links()[1].mass, 3.0);
  EXPECT_NEAR(m->links()[1].com.y(), (2 * 0.25 + 1 * 0.5) / 3, 1e-12);
  EXPECT_NEAR(m->links()[1].inertia,
              0.02 + 2 * std::pow(0.25 - 1.0 / 3, 2) + std::pow(0.5 - 1.0 / 3, 2), 1e-12);
  EXPECT_EQ(m->contacts()[0].link, 1);
  EXPECT_NEAR(m->contacts()[0].local.x(), 0.1, 1e-12);
  EXPECT_NEAR(m->contacts()[0].local.y(), 0.5, 1e-12);
}

TEST(UrdfImport, Errors) {
  const std::string a = LinkXml("a", 1), b = LinkXml("b", 2), c = LinkXml("c", 1);
  EXPECT_THAT(Error(Robot(a)), HasSubstr("has no joints"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j1", "a", "b") + JointXml("j2", "b", "a"))),
              HasSubstr("cycle"));
  EXPECT_THAT(Error(Robot(a + b + c + JointXml("j1", "a", "b") + JointXml("j2", "b", "c") +
                          JointXml("j3", "c", "b"))),
              HasSubstr("link 'b' is the child of both joints 'j1' and 'j3'"));
  EXPECT_THAT(Error(Robot(a + b + c + JointXml("j1", "a", "b") + JointXml("j2", "a", "c"))),
              HasSubstr("not a chain: link 'a' has two child joints"));
  EXPECT_THAT(Error(Robot(a + LinkXml("b", 0) + JointXml("j", "a", "b"))),
              HasSubstr("link 'b' must have a positive mass"));
  EXPECT_THAT(Error(Robot(a + LinkXml("b", -1) + JointXml("j", "a", "b"))),
              HasSubstr("link 'b' must have a positive mass"));
  EXPECT_THAT(Error(Robot(a + "<link name=\"b\"/>" + JointXml("j", "a", "b"))),
              HasSubstr("link 'b' must have a positive mass"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b", "0 0 1"))),
              HasSubstr("joint 'j' turns about (0, 0, 1), not the plane normal"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b", "1 0 0", "prismatic"))),
              HasSubstr("joint 'j' is not revolute, continuous or fixed"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "x"))),
              HasSubstr("joint 'j' refers to link 'x', which does not exist"));
  EXPECT_THAT(Error("<robot name=\"r\"><link name=\"a\">"), HasSubstr("malformed URDF"));
  EXPECT_THAT(Error("<notarobot/>"), HasSubstr("malformed URDF"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b")),
                    R"({"contacts": [{"name": "tip", "link": "palm", "position": [0, 0]}]})"),
              HasSubstr("contact 'tip' is on link 'palm', which does not exist"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b")), "{\"contacts\": ["),
              HasSubstr("contacts sidecar is not valid JSON"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b")),
                    R"({"friction": 0.6, "friction": 0.1, "contacts": []})"),
              HasSubstr("contacts sidecar is ambiguous JSON: the key 'friction' appears twice"));
  EXPECT_THAT(
      Error(Robot(a + b + JointXml("j", "a", "b")), R"({"robot": "other", "contacts": []})"),
      HasSubstr("sidecar is for robot 'other'"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b")),
                    R"({"contacts": [{"name": "tip", "link": "b"}]})"),
              HasSubstr("contact 'tip' needs 'position'"));
  std::string no_effort =
      "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
      "<child link=\"b\"/><axis xyz=\"0 1 0\"/></joint>";
  EXPECT_THAT(Error(Robot(a + b + no_effort)), HasSubstr("joint 'j' needs <limit effort"));
}

// Issue 15: urdfdom reads a number it cannot parse as 0, so "nan" was reported as "got 0"; and
// a 1e308 kg link was registered (the daemon then crashed building its map).
TEST(UrdfImport, NumbersAreCheckedAsWritten) {
  const std::string a = LinkXml("a", 1), b = LinkXml("b", 2);
  auto with_mass = [&](const std::string& text) {
    std::string link = LinkXml("b", 2);
    link.replace(link.find("2.000000"), 8, text);
    return Robot(a + link + JointXml("j", "a", "b"));
  };
  for (const char* text : {"nan", "NaN", "inf", "1e999", "abc", "0x10", "1 2"}) {
    EXPECT_THAT(Error(with_mass(text)), HasSubstr(std::string("URDF link 'b' <mass value=...>: '") +
                                                  text + "' is not a finite number"))
        << text;
  }
  EXPECT_THAT(Error(with_mass("1e308")),
              HasSubstr("link 'b' must have a positive mass in [1e-06, 10000] kg, got 1e+308"));
  EXPECT_THAT(Error(Robot(a + b + JointXml("j", "a", "b", "0 -1 0", "revolute", "0 0 nan"))),
              HasSubstr("URDF joint 'j' <origin xyz=...>: '0 0 nan' is not 3 finite numbers"));
  std::string effort = JointXml("j", "a", "b");
  effort.replace(effort.find("effort=\"50\""), 11, "effort=\"1e20\"");
  EXPECT_THAT(Error(Robot(a + b + effort)),
              HasSubstr("joint 'j' torque limit must be in [0.001, 10000] Nm, got 1e+20"));
}

// Surfaces refuse unknown keys; so does the contacts sidecar (a typo was silently ignored).
TEST(UrdfImport, SidecarRefusesUnknownKeys) {
  const std::string urdf = Robot(LinkXml("a", 1) + LinkXml("b", 2) + JointXml("j", "a", "b"));
  EXPECT_THAT(Error(urdf, R"({"contacts": [], "frction": 0.6})"),
              HasSubstr("contacts sidecar has unknown field 'frction' (expected one of: robot, "
                        "friction, contacts)"));
  EXPECT_THAT(
      Error(urdf, R"({"contacts": [{"name": "tip", "link": "b", "position": [0, 0], "pos": 1}]})"),
      HasSubstr("contacts[0] has unknown field 'pos'"));
  const std::string long_key = std::string(1 << 20, 'x');
  const std::string message = Error(urdf, "{\"contacts\": [], \"" + long_key + "\": 1}");
  EXPECT_LT(message.size(), 300u);
  EXPECT_THAT(message, HasSubstr("(1048576 bytes)"));
}

TEST(UrdfImport, AThousandJointChainIsRefused) {
  std::string body = LinkXml("l0", 1);
  for (int i = 1; i <= 1000; ++i) {
    body += LinkXml("l" + std::to_string(i), 1) +
            JointXml("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  }
  EXPECT_THAT(Error(Robot(body), R"({"contacts": []})"),
              HasSubstr("has 1000 joints; at most 32 are supported"));
}

// TinyXML (Debian's 2.6.2) steps over a UTF-8 lead byte's whole sequence: a URDF ending in
// one (here 0xF0, a 4-byte lead) made it read past the end of its buffer (found by fuzz_robot;
// tests/fuzz/regressions/fuzz_robot/tinyxml-cut-utf8-lead). Text that is not UTF-8, or holds a
// NUL, is refused before the XML parser sees it.
TEST(UrdfImport, TextThatIsNotUtf8IsRefusedBeforeTheXmlParser) {
  const std::string urdf = Robot(LinkXml("a", 1) + LinkXml("b", 2) + JointXml("j", "a", "b"));
  const std::string cut = urdf.substr(0, urdf.size() - 20) + "\xff\xff_\xf0";
  EXPECT_THAT(Error(cut), HasSubstr("URDF is not UTF-8 text (byte "));
  EXPECT_THAT(Error(std::string("<robot name=\"r\0\"/>", 17)),
              HasSubstr("URDF holds a NUL byte (byte 14)"));
  EXPECT_THAT(Error(urdf, "{\"contacts\": [], \"robot\": \"\xc3\"}"),
              HasSubstr("contacts sidecar is not UTF-8 text"));
  EXPECT_TRUE(ParseRobot(urdf, kContacts).ok());
}

TEST(UrdfImport, MissingFileIsNotFound) {
  auto m = LoadRobotFiles("/nonexistent/robot.urdf", "/nonexistent/c.json");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace foothold::robot
