#include "core/pim/internal/placement.h"

#include <cmath>

namespace foothold::pim {

std::vector<ik::SurfaceTarget> Placement::Targets() const {
  std::vector<ik::SurfaceTarget> targets;
  targets.reserve(contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) targets.push_back({contacts[i], s[i]});
  return targets;
}

Placement PlacementAt(ContactState state, const std::vector<double>& s,
                      const ContactGeometry& geometry) {
  Placement p;
  p.state = state;
  p.contacts = ActiveContacts(state);
  p.s = s;
  const std::size_t n = p.contacts.size();
  p.parent.assign(n, -1);
  p.chord.assign(n, 0.0);
  p.side.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (auto d = geometry.RigidDistance(p.contacts[j], p.contacts[i])) {
        p.parent[i] = static_cast<int>(j);
        p.chord[i] = *d;
        p.side[i] = s[i] >= s[j] ? 1 : -1;
        break;
      }
    }
  }
  return p;
}

std::optional<Placement> NearestPlacement(ContactState state, const kinematics::Kinematics& k,
                                          const geometry::Surface& surface,
                                          const ContactGeometry& geometry) {
  std::vector<double> s;
  for (int c : ActiveContacts(state)) s.push_back(surface.ClosestPoint(k.ContactPosition(c)).s);
  Placement p = PlacementAt(state, s, geometry);
  for (std::size_t i = 0; i < p.contacts.size(); ++i) {
    if (p.parent[i] < 0) continue;
    const std::optional<double> chord =
        ChordPoint(surface, p.s[p.parent[i]], p.chord[i], p.side[i]);
    if (!chord) return std::nullopt;
    p.s[i] = *chord;
  }
  return p;
}

Placement PlacementOf(const Sample& sample, const ContactGeometry& geometry) {
  return PlacementAt(sample.state, sample.s, geometry);
}

std::optional<Placement> Midpoint(const Placement& a, const Placement& b,
                                  const geometry::Surface& surface) {
  Placement m = a;
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    if (a.parent[i] < 0) {
      m.s[i] = 0.5 * (a.s[i] + b.s[i]);
      continue;
    }
    if (a.side[i] != b.side[i]) return std::nullopt;
    const std::optional<double> s = ChordPoint(surface, m.s[a.parent[i]], a.chord[i], a.side[i]);
    if (!s) return std::nullopt;
    m.s[i] = *s;
  }
  return m;
}

ContactState MovingGroup(const Placement& p, int coordinate) {
  // The contacts joined to it through parents, both ways: a sample may hold a group on the
  // lattice by a member that is not the group's first (sampling.h), and the whole group moves.
  ContactState group = With(0, p.contacts[coordinate]);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < p.contacts.size(); ++i) {
      const int j = p.parent[i];
      if (j < 0 || Has(group, p.contacts[i]) == Has(group, p.contacts[j])) continue;
      group = With(With(group, p.contacts[i]), p.contacts[j]);
      grew = true;
    }
  }
  return group;
}

int MovingContact(const Placement& a, const Placement& b, double tol) {
  int moving = -1;
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    if (a.parent[i] >= 0) {
      if (a.side[i] != b.side[i]) return -2;
      continue;
    }
    if (std::abs(a.s[i] - b.s[i]) <= tol) continue;
    if (moving != -1) return -2;
    moving = static_cast<int>(i);
  }
  return moving;
}

}  // namespace foothold::pim
