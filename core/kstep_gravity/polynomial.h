// Real roots and ranges of low-degree polynomials on an interval, in closed form.
//
// A parabolic flight against a line is a quadratic in time, against a circle a quartic. The
// quadratic is solved directly (the cancellation-free form); the quartic's derivative is a
// cubic, solved in closed form (trigonometric or Cardano), which splits the interval into
// pieces where the quartic is monotone, so each piece holds at most one root, found by
// bisection to the last bit. No time stepping of the flight is involved.
#ifndef FOOTHOLD_CORE_KSTEP_GRAVITY_POLYNOMIAL_H_
#define FOOTHOLD_CORE_KSTEP_GRAVITY_POLYNOMIAL_H_

#include <array>
#include <optional>

namespace foothold::kstep_gravity::internal {

// A few roots or interval ends (at most 8), without the heap (the query solves thousands of these).
class Roots {
 public:
  void push_back(double t) { values_[size_++] = t; }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double operator[](int i) const { return values_[i]; }
  double* begin() { return values_.data(); }
  double* end() { return values_.data() + size_; }
  const double* begin() const { return values_.data(); }
  const double* end() const { return values_.data() + size_; }

 private:
  std::array<double, 8> values_{};
  int size_ = 0;
};

// c[0] + c[1] t + ... + c[n] t^n.
template <size_t N>
double Evaluate(const std::array<double, N>& c, double t) {
  double value = 0.0;
  for (size_t i = N; i-- > 0;) value = value * t + c[i];
  return value;
}

// Real roots of c0 + c1 t + c2 t^2, ascending (degenerate degrees handled; none if all zero).
Roots QuadraticRoots(double c0, double c1, double c2);
// Real roots of c0 + c1 t + c2 t^2 + c3 t^3, ascending, each polished by Newton steps.
Roots CubicRoots(double c0, double c1, double c2, double c3);

// Times in [lo, hi] where the quartic's derivative vanishes, with lo and hi: the ends of its
// monotone pieces, ascending. Preconditions: lo <= hi, finite.
Roots MonotonePieces(const std::array<double, 5>& quartic, double lo, double hi);

// The first t in [lo, hi] where the quartic reaches `level` (f(t) - level changes sign or is
// zero), or nullopt. Preconditions: lo <= hi, finite.
std::optional<double> FirstQuarticCrossing(const std::array<double, 5>& quartic, double level,
                                           double lo, double hi);

// Smallest and largest value of the quartic on [lo, hi].
struct Range {
  double min = 0.0;
  double max = 0.0;
};
Range QuarticRange(const std::array<double, 5>& quartic, double lo, double hi);

}  // namespace foothold::kstep_gravity::internal

#endif  // FOOTHOLD_CORE_KSTEP_GRAVITY_POLYNOMIAL_H_
