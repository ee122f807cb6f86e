// Contact states (thesis 3.2.1): which designated contact points of the robot touch the surface.
// Bit i of a ContactState is contact i of the RobotModel. Two states are adjacent when they
// differ in exactly one contact (one contact made or broken).
#ifndef FOOTHOLD_CORE_PIM_CONTACT_STATE_H_
#define FOOTHOLD_CORE_PIM_CONTACT_STATE_H_

#include <bit>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foothold::pim {

using ContactState = std::uint32_t;

inline constexpr int kMaxContacts = 16;

inline int NumActive(ContactState state) { return std::popcount(state); }
inline bool Has(ContactState state, int contact) { return (state >> contact) & 1u; }
inline ContactState With(ContactState state, int contact) { return state | (1u << contact); }
inline ContactState Without(ContactState state, int contact) { return state & ~(1u << contact); }
inline bool Adjacent(ContactState a, ContactState b) { return std::popcount(a ^ b) == 1; }

// Active contact indices in increasing order (the robot's chain order).
std::vector<int> ActiveContacts(ContactState state);

// "heel+toe", or "none"; names indexed by contact.
std::string StateName(ContactState state, const std::vector<std::string>& contact_names);
// The inverse of StateName; nullopt for a name that is not a contact (or one given twice).
std::optional<ContactState> StateFromName(std::string_view name,
                                          const std::vector<std::string>& contact_names);

}  // namespace foothold::pim

#endif  // FOOTHOLD_CORE_PIM_CONTACT_STATE_H_
