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

std::optional<ContactState> StateFromName(std::string_view name,
                                          const std::vector<std::string>& contact_names) {
  if (name == "none") return ContactState{0};
  ContactState state = 0;
  while (true) {
    const std::size_t plus = name.find('+');
    const std::string_view part = name.substr(0, plus);
    int found = -1;
    for (int i = 0; i < static_cast<int>(contact_names.size()) && i < kMaxContacts; ++i) {
      if (contact_names[i] == part) found = i;
    }
    if (found < 0 || Has(state, found)) return std::nullopt;
    state = With(state, found);
    if (plus == std::string_view::npos) return state;
    name.remove_prefix(plus + 1);
  }
}

}  // namespace foothold::pim
