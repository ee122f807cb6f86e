#include "core/pim/contact_state.h"

namespace foothold::pim {

std::vector<int> ActiveContacts(ContactState state) {
  std::vector<int> active;
  for (int i = 0; i < kMaxContacts; ++i) {
    if (Has(state, i)) active.push_back(i);
  }
  return active;
}

std::string StateName(ContactState state, const std::vector<std::string>& contact_names) {
  std::string name;
  for (int i : ActiveContacts(state)) {
    if (!name.empty()) name += '+';
    // Appended piecewise: GCC 12 at -O3 warns (-Wrestrict, falsely) on operator+ of a literal.
    if (i < static_cast<int>(contact_names.size())) {
      name += contact_names[i];
    } else {
      name += '#';
      name += std::to_string(i);
    }
  }
  return name.empty() ? "none" : name;
}

}  // namespace foothold::pim
