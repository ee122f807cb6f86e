#include "core/ik/penetration.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace foothold::ik {
namespace {

using geometry::Loop;
using geometry::LoopShape;
using robot::Vec2;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parameters t in [0, 1] where a + t (b - a) meets the segment [c, d]; a collinear overlap
// contributes both of its ends.
void SegmentHits(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double tolerance,
                 std::vector<double>& ts) {
  const Vec2 r = b - a, s = d - c, w = c - a;
  const double rr = r.squaredNorm();
  const double denom = Cross(r, s);
  const double eps = 1e-12;
  if (std::abs(denom) > eps * std::sqrt(rr * s.squaredNorm())) {
    const double t = Cross(w, s) / denom, u = Cross(w, r) / denom;
    if (t >= -eps && t <= 1 + eps && u >= -eps && u <= 1 + eps)
      ts.push_back(std::clamp(t, 0.0, 1.0));
    return;
  }
  if (std::abs(Cross(w, r)) > tolerance * std::sqrt(rr)) return;  // parallel, apart
  const double t0 = w.dot(r) / rr, t1 = (d - a).dot(r) / rr;
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
  if (lo <= hi) {
    ts.push_back(lo);
    ts.push_back(hi);
  }
}

void CircleHits(const Vec2& a, const Vec2& b, const Vec2& center, double radius,
                std::vector<double>& ts) {
  const Vec2 r = b - a, w = a - center;
  const double qa = r.squaredNorm(), qb = 2 * w.dot(r), qc = w.squaredNorm() - radius * radius;
  const double disc = qb * qb - 4 * qa * qc;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  for (double t : {(-qb - root) / (2 * qa), (-qb + root) / (2 * qa)}) {
    if (t >= 0.0 && t <= 1.0) ts.push_back(t);
  }
}

void LoopHits(const Loop& loop, const Vec2& a, const Vec2& b, double tolerance,
              std::vector<double>& ts) {
  if (loop.shape == LoopShape::kCircle) {
    CircleHits(a, b, loop.center, loop.radius, ts);
    return;
  }
  const int n = static_cast<int>(loop.vertices.size());
  const int edges = loop.closed() ? n : n - 1;
  for (int e = 0; e < edges; ++e) {
    SegmentHits(a, b, loop.vertices[e], loop.vertices[(e + 1) % n], tolerance, ts);
  }
}

// Every active contact lies on the surface (within `tolerance`): "" if so, else why not.
// Marks them in `active` and collects their positions.
std::string ActiveContactsOnSurface(const kinematics::Kinematics& k,
                                    const geometry::Surface& surface,
                                    const std::vector<int>& active_contacts, double tolerance,
                                    std::vector<bool>& active, std::vector<Vec2>& points) {
  for (int c : active_contacts) {
    active[c] = true;
    const Vec2 p = k.ContactPosition(c);
    points.push_back(p);
    const double d = surface.SignedDistance(p);
    if (std::abs(d) > tolerance) {
      return absl::StrFormat("active contact %s is %.3g m %s the surface",
                             k.model().contacts()[c].name, std::abs(d), d > 0 ? "off" : "inside");
    }
  }
  return "";
}

}  // namespace

BodyCheck CheckBodyAgainstSurface(const kinematics::Kinematics& k, const geometry::Surface& surface,
                                  const std::vector<int>& active_contacts, double tolerance) {
  const robot::RobotModel& model = k.model();
  std::vector<bool> active(model.num_contacts(), false);
  std::vector<Vec2> active_points;
  BodyCheck out;
  out.reason =
      ActiveContactsOnSurface(k, surface, active_contacts, tolerance, active, active_points);
  if (!out.reason.empty()) {
    out.ok = false;
    return out;
  }
  auto near_active = [&](const Vec2& p) {
    for (const Vec2& a : active_points) {
      if ((a - p).norm() <= tolerance) return true;
    }
    return false;
  };
  std::vector<double> ts;
  const auto& segments = model.body_segments();
  for (int si = 0; si < static_cast<int>(segments.size()); ++si) {
    const robot::BodySegment& seg = segments[si];
    const Vec2 a = k.Point(seg.link, seg.a), b = k.Point(seg.link, seg.b);
    const std::string& link = model.links()[seg.link].name;
    const bool end_a = seg.contact_a >= 0 && active[seg.contact_a];
    const bool end_b = seg.contact_b >= 0 && active[seg.contact_b];
    auto fail = [&](const std::string& why) {
      out.ok = false;
      out.segment = si;
      out.reason = absl::StrFormat("link %s %s", link, why);
      return out;
    };
    // Ends that are not active contacts must be clear of the surface.
    for (const auto& [p, is_active] : {std::pair{a, end_a}, std::pair{b, end_b}}) {
      const double d = surface.SignedDistance(p);
      if (d < -tolerance)
        return fail(absl::StrFormat("is inside an obstacle at (%.3f, %.3f)", p.x(), p.y()));
      if (!is_active && d <= tolerance && !near_active(p)) {
        return fail(absl::StrFormat("touches the surface at (%.3f, %.3f), not at an active contact",
                                    p.x(), p.y()));
      }
    }
    if (surface.SegmentInFreeSpace(a, b)) continue;  // the common case: clear in between

    // Split the segment where it meets the surface; each piece then lies on one side.
    ts.assign({0.0, 1.0});
    for (const Loop& loop : surface.loops()) LoopHits(loop, a, b, tolerance, ts);
    std::sort(ts.begin(), ts.end());
    const double length = (b - a).norm();
    const bool may_lie_along = end_a && end_b;
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
      if ((ts[i + 1] - ts[i]) * length <= 2 * tolerance) continue;  // a touch point, below
      const Vec2 mid = a + 0.5 * (ts[i] + ts[i + 1]) * (b - a);
      const double d = surface.SignedDistance(mid);
      if (d < -tolerance) {
        return fail(absl::StrFormat("penetrates the surface near (%.3f, %.3f)", mid.x(), mid.y()));
      }
      if (d <= tolerance && !may_lie_along) {
        return fail(
            absl::StrFormat("lies along the surface near (%.3f, %.3f) between points "
                            "that are not both active contacts",
                            mid.x(), mid.y()));
      }
    }
    if (may_lie_along) continue;
    for (double t : ts) {
      const Vec2 p = a + t * (b - a);
      if (std::abs(surface.SignedDistance(p)) > tolerance) continue;  // a piece end, not a touch
      if (!near_active(p)) {
        return fail(absl::StrFormat("touches the surface at (%.3f, %.3f), not at an active contact",
                                    p.x(), p.y()));
      }
    }
  }
  return out;
}

}  // namespace foothold::ik
