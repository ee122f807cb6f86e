#include "sim/contact_watch.h"

namespace foothold::sim {

const char* OffPlanKindName(OffPlanKind kind) {
  switch (kind) {
    case OffPlanKind::kMade:
      return "made";
    case OffPlanKind::kBroken:
      return "broken";
    case OffPlanKind::kLink:
      return "link";
  }
  return "?";
}

ContactWatch::ContactWatch(const robot::RobotModel& model, double merge_gap)
    : merge_gap_(merge_gap) {
  for (const robot::ContactPoint& c : model.contacts()) {
    made_.push_back({OffPlanKind::kMade, c.name});
    broken_.push_back({OffPlanKind::kBroken, c.name});
  }
  for (const robot::Link& l : model.links()) links_.push_back({OffPlanKind::kLink, l.name});
}

void ContactWatch::Step(Channel& c, bool off, double t, int waypoint) {
  if (!off) {
    c.open = false;
    return;
  }
  if (c.last >= 0 && (c.open || t - events_[c.last].end <= merge_gap_)) {
    events_[c.last].end = t;
  } else {
    c.last = static_cast<int>(events_.size());
    events_.push_back({c.kind, c.name, t, t, waypoint});
  }
  c.open = true;
}

void ContactWatch::Observe(double t, int waypoint, pim::ContactState touching, std::uint64_t links,
                           pim::ContactState loaded, pim::ContactState may_touch) {
  for (int c = 0; c < static_cast<int>(made_.size()); ++c) {
    Step(made_[c], pim::Has(touching, c) && !pim::Has(may_touch, c), t, waypoint);
    Step(broken_[c], pim::Has(loaded, c) && !pim::Has(touching, c), t, waypoint);
  }
  for (int l = 0; l < static_cast<int>(links_.size()); ++l)
    Step(links_[l], (links >> l) & 1u, t, waypoint);
}

}  // namespace foothold::sim
