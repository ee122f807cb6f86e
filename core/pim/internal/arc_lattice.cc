#include "core/pim/internal/arc_lattice.h"

#include <algorithm>
#include <cmath>

namespace foothold::pim {
namespace {

// An interval of the fine lattice: positions first * step to last * step.
struct Interval {
  long first = 0;
  long last = 0;
  // Cut from what is left at the profile's end after the coarsest intervals (rule 1): as narrow
  // as that remainder happens to be, so it sets no neighbour's width (rule 3).
  bool tail = false;
  long width() const { return last - first; }
};

// The arc lengths at which the profile can turn (its vertices) and the fine lattice's points:
// between two of them the ground is straight or nearly so, so checking them bounds how far it
// strays from a line.
std::vector<double> Checkpoints(const geometry::Surface& surface, double step, long fine_last) {
  std::vector<double> out;
  for (int l = 0; l < surface.num_loops(); ++l) {
    const std::vector<geometry::Vec2>& v = surface.loops()[l].vertices;
    double s = surface.loop_start(l);
    out.push_back(s);
    for (std::size_t i = 1; i < v.size(); ++i) {
      s += (v[i] - v[i - 1]).norm();
      out.push_back(std::min(s, surface.total_length()));
    }
  }
  for (long k = 0; k <= fine_last; ++k) out.push_back(static_cast<double>(k) * step);
  std::sort(out.begin(), out.end());
  return out;
}

// How far the profile strays over [a, b] from the straight line through its ends.
double Deviation(const geometry::Surface& surface, const std::vector<double>& checkpoints, double a,
                 double b) {
  const geometry::Vec2 p = surface.PointAt(a).position;
  const geometry::Vec2 d = surface.PointAt(b).position - p;
  const double length = d.norm();
  double worst = 0.0;
  for (auto it = std::upper_bound(checkpoints.begin(), checkpoints.end(), a);
       it != checkpoints.end() && *it < b; ++it) {
    const geometry::Vec2 w = surface.PointAt(*it).position - p;
    const double off = length > 0.0 ? std::abs(w.x() * d.y() - w.y() * d.x()) / length : w.norm();
    worst = std::max(worst, off);
  }
  return worst;
}

}  // namespace

ArcLattice::ArcLattice(const geometry::Surface& surface, double step, double coarsest_step)
    : nominal_step_(step) {
  const double length = surface.total_length();
  const long fine_last = static_cast<long>(std::floor(length / step));
  long coarse = 1;
  while (static_cast<double>(coarse * 2) * step <= coarsest_step * (1.0 + 1e-9)) coarse *= 2;
  std::vector<Interval> intervals;
  if (coarse > 1 && fine_last > 0) {
    // Rule 1: the coarsest intervals, the remainder at the end cut into widths of powers of two.
    long at = 0;
    for (long w = coarse; w >= 1; w /= 2) {
      while (at + w <= fine_last) {
        intervals.push_back({at, at + w, w < coarse});
        at += w;
        if (w < coarse) break;  // each smaller width once: the remainder's binary digits
      }
    }
    const std::vector<double> checkpoints = Checkpoints(surface, step, fine_last);
    // Rule 2: split what is not straight enough, with one interval of its width either side.
    for (std::size_t i = 0; i < intervals.size();) {
      const Interval iv = intervals[i];
      const double a = std::max(0.0, static_cast<double>(iv.first - iv.width()) * step);
      const double b = std::min(length, static_cast<double>(iv.last + iv.width()) * step);
      if (iv.width() > 1 && Deviation(surface, checkpoints, a, b) > kStraightWithin) {
        const long mid = iv.first + iv.width() / 2;
        intervals[i] = {iv.first, mid, iv.tail};
        intervals.insert(intervals.begin() + static_cast<long>(i) + 1, {mid, iv.last, iv.tail});
        continue;  // the first half is checked next
      }
      ++i;
    }
    // Rule 3: no interval more than twice as wide as a neighbour that is not the tail.
    auto narrower = [&](std::size_t i, long w) {
      return !intervals[i].tail && w > 2 * intervals[i].width();
    };
    for (bool split = true; split;) {
      split = false;
      for (std::size_t i = 0; i < intervals.size(); ++i) {
        const long w = intervals[i].width();
        if (!(i > 0 && narrower(i - 1, w)) && !(i + 1 < intervals.size() && narrower(i + 1, w)))
          continue;
        const long mid = intervals[i].first + w / 2;
        const Interval right{mid, intervals[i].last, intervals[i].tail};
        intervals[i].last = mid;
        intervals.insert(intervals.begin() + static_cast<long>(i) + 1, right);
        split = true;
      }
    }
  }
  regular_ = std::all_of(intervals.begin(), intervals.end(),
                         [](const Interval& iv) { return iv.width() == 1; });
  if (regular_) {
    for (long k = 0; k <= fine_last; ++k) positions_.push_back(static_cast<double>(k) * step);
    return;
  }
  for (const Interval& iv : intervals) positions_.push_back(static_cast<double>(iv.first) * step);
  positions_.push_back(static_cast<double>(intervals.back().last) * step);
}

double ArcLattice::SpacingAt(double s) const {
  if (regular_ || positions_.size() < 2) return nominal_step_;
  const std::size_t n = positions_.size();
  auto gap = [&](std::size_t i) { return positions_[i + 1] - positions_[i]; };
  const std::size_t above = static_cast<std::size_t>(
      std::upper_bound(positions_.begin(), positions_.end(), s) - positions_.begin());
  // At a position, to rounding: the wider of the gaps beside it.
  auto beside = [&](std::size_t i) {
    return std::max(i > 0 ? gap(i - 1) : 0.0, i + 1 < n ? gap(i) : 0.0);
  };
  if (above < n && positions_[above] - s <= 1e-9) return beside(above);
  if (above > 0 && s - positions_[above - 1] <= 1e-9) return beside(above - 1);
  if (above == 0) return gap(0);
  if (above == n) return gap(n - 2);
  return gap(above - 1);
}

}  // namespace foothold::pim
