#include "core/pim/internal/model_fingerprint.h"

#include <string>

#include "core/common/byte_io.h"

namespace foothold::pim {
namespace {

void Name(ByteWriter& w, const std::string& name) {
  w.U32(static_cast<std::uint32_t>(name.size()));
  w.Raw(name);
}

void Point(ByteWriter& w, const robot::Vec2& p) {
  w.F64(p.x());
  w.F64(p.y());
}

}  // namespace

std::uint64_t ModelFingerprint(const robot::RobotModel& model) {
  ByteWriter w;
  Name(w, model.name());
  w.U32(static_cast<std::uint32_t>(model.num_links()));
  for (const robot::Link& link : model.links()) {
    Name(w, link.name);
    w.F64(link.mass);
    Point(w, link.com);
    w.F64(link.inertia);
  }
  w.U32(static_cast<std::uint32_t>(model.num_joints()));
  for (const robot::Joint& joint : model.joints()) {
    Name(w, joint.name);
    Point(w, joint.origin);
    w.F64(joint.offset);
    w.F64(joint.direction);
    w.F64(joint.lower);
    w.F64(joint.upper);
    w.F64(joint.torque_limit);
  }
  w.U32(static_cast<std::uint32_t>(model.num_contacts()));
  for (const robot::ContactPoint& contact : model.contacts()) {
    Name(w, contact.name);
    w.U32(static_cast<std::uint32_t>(contact.link));
    Point(w, contact.local);
  }
  w.F64(model.default_friction());
  const std::uint64_t fingerprint = Fnv1a64(w.bytes());
  return fingerprint == 0 ? 1 : fingerprint;  // 0 means "not recorded" in a map's bytes
}

}  // namespace foothold::pim
