// Contact changes that happen in simulation but not in the plan, as intervals of time:
//  * kMade: a designated contact touches the ground while the plan has it neither in the state
//    in play nor within `slack` of the ground (so the approach and lift-off of a planned contact,
//    where tracking lags by millimetres, is not counted);
//  * kBroken: a contact that carries load in the plan does not touch;
//  * kLink: a link's capsule touches the ground (the body, not a designated point).
// Chatter is one event: an event that starts again within `merge_gap` of its end continues.
#ifndef FOOTHOLD_SIM_CONTACT_WATCH_H_
#define FOOTHOLD_SIM_CONTACT_WATCH_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/pim/contact_state.h"
#include "core/robot/model.h"

namespace foothold::sim {

enum class OffPlanKind { kMade, kBroken, kLink };

struct OffPlanContact {
  OffPlanKind kind = OffPlanKind::kMade;
  std::string name;    // the contact's or the link's
  double start = 0.0;  // s, simulated
  double end = 0.0;    // s: the last instant it was seen
  int waypoint = 0;    // nearest waypoint at the start
};

// "made", "broken", "link".
const char* OffPlanKindName(OffPlanKind kind);

class ContactWatch {
 public:
  // Preconditions: the robot has at most 64 links.
  ContactWatch(const robot::RobotModel& model, double merge_gap);

  // One instant: what touches in simulation (`links`: bit l for link l), what the plan loads
  // and what it lets touch.
  void Observe(double t, int waypoint, pim::ContactState touching, std::uint64_t links,
               pim::ContactState loaded, pim::ContactState may_touch);

  const std::vector<OffPlanContact>& events() const { return events_; }

 private:
  struct Channel {
    OffPlanKind kind;
    std::string name;
    int last = -1;      // its latest event, or -1
    bool open = false;  // that event still going on
  };
  void Step(Channel& c, bool off, double t, int waypoint);

  double merge_gap_;
  std::vector<Channel> made_, broken_, links_;
  std::vector<OffPlanContact> events_;
};

}  // namespace foothold::sim

#endif  // FOOTHOLD_SIM_CONTACT_WATCH_H_
