#include "core/kstep_gravity/polynomial.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foothold::kstep_gravity::internal {
namespace {

// Newton steps on a cubic from a closed-form estimate (which loses digits near double roots).
double PolishCubicRoot(double c0, double c1, double c2, double c3, double t) {
  for (int step = 0; step < 4; ++step) {
    const double f = ((c3 * t + c2) * t + c1) * t + c0;
    const double df = (3.0 * c3 * t + 2.0 * c2) * t + c1;
    if (df == 0.0 || !std::isfinite(df)) break;
    const double next = t - f / df;
    if (!std::isfinite(next)) break;
    t = next;
  }
  return t;
}

// Bisection for the sign change of f - level on [lo, hi], where f is monotone and the ends
// have opposite signs (or one is zero): the smallest point found where the sign flips.
double Bisect(const std::array<double, 5>& f, double level, double lo, double hi) {
  const bool lo_negative = Evaluate(f, lo) - level < 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((Evaluate(f, mid) - level < 0.0) == lo_negative) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return (Evaluate(f, lo) - level == 0.0) ? lo : hi;
}

}  // namespace

Roots QuadraticRoots(double c0, double c1, double c2) {
  Roots roots;
  if (c2 == 0.0) {
    if (c1 != 0.0) roots.push_back(-c0 / c1);
    return roots;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return roots;
  if (disc == 0.0) {
    roots.push_back(-c1 / (2.0 * c2));
    return roots;
  }
  // q has the sign of c1, so no cancellation: the roots are q / c2 and c0 / q.
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  roots.push_back(q / c2);
  if (q != 0.0) roots.push_back(c0 / q);
  std::sort(roots.begin(), roots.end());
  return roots;
}

Roots CubicRoots(double c0, double c1, double c2, double c3) {
  // A leading coefficient negligible against the others is a lower degree (a flight whose
  // cubic term u.g vanishes, for instance).
  const double scale = std::max({std::abs(c0), std::abs(c1), std::abs(c2)});
  if (c3 == 0.0 || std::abs(c3) <= 1e-14 * scale) return QuadraticRoots(c0, c1, c2);
  const double a = c2 / c3, b = c1 / c3, c = c0 / c3;
  // Depressed cubic x^3 + p x + q with t = x - a/3.
  const double p = b - a * a / 3.0;
  const double q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  const double shift = -a / 3.0;
  Roots roots;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  if (disc > 0.0) {
    const double sq = std::sqrt(disc);
    roots.push_back(std::cbrt(-q / 2.0 + sq) + std::cbrt(-q / 2.0 - sq) + shift);
  } else if (p == 0.0) {
    roots.push_back(shift);
  } else {
    // Three real roots (or a double one): the trigonometric form.
    const double m = 2.0 * std::sqrt(-p / 3.0);
    const double arg = std::clamp(3.0 * q / (p * m), -1.0, 1.0);
    const double phi = std::acos(arg) / 3.0;
    for (int k = 0; k < 3; ++k) {
      roots.push_back(m * std::cos(phi - 2.0 * std::numbers::pi * k / 3.0) + shift);
    }
  }
  for (double& r : roots) r = PolishCubicRoot(c0, c1, c2, c3, r);
  std::sort(roots.begin(), roots.end());
  return roots;
}

Roots MonotonePieces(const std::array<double, 5>& f, double lo, double hi) {
  Roots ends;
  ends.push_back(lo);
  for (double t : CubicRoots(f[1], 2.0 * f[2], 3.0 * f[3], 4.0 * f[4])) {
    if (t > lo && t < hi) ends.push_back(t);
  }
  ends.push_back(hi);
  return ends;
}

std::optional<double> FirstQuarticCrossing(const std::array<double, 5>& f, double level, double lo,
                                           double hi) {
  const Roots ends = MonotonePieces(f, lo, hi);
  for (int i = 0; i + 1 < ends.size(); ++i) {
    const double a = Evaluate(f, ends[i]) - level;
    if (a == 0.0) return ends[i];
    const double b = Evaluate(f, ends[i + 1]) - level;
    if ((a < 0.0) != (b < 0.0) || b == 0.0) return Bisect(f, level, ends[i], ends[i + 1]);
  }
  return std::nullopt;
}

Range QuarticRange(const std::array<double, 5>& f, double lo, double hi) {
  Range range{Evaluate(f, lo), Evaluate(f, lo)};
  for (double t : MonotonePieces(f, lo, hi)) {
    const double value = Evaluate(f, t);
    range.min = std::min(range.min, value);
    range.max = std::max(range.max, value);
  }
  return range;
}

}  // namespace foothold::kstep_gravity::internal
