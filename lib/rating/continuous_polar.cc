#include "lib/rating/continuous_polar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/units.h"

namespace orc::rating {
namespace {

constexpr double kPi = units::kPi;
constexpr double kTwoPi = 2 * units::kPi;
constexpr double kAngleSlack = 1e-9;     // rad
constexpr double kSameSampleRad = 1e-7;  // samples closer than this are one

struct Point {
  double x, y;
};

double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain: the hull counter-clockwise, without collinear points.
std::vector<Point> ConvexHull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end(),
                           [](const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }),
               points.end());
  if (points.size() < 3) return points;
  std::vector<Point> hull(2 * points.size());
  size_t k = 0;
  for (const Point& p : points) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

double PolarAngle(const Point& p) {
  double a = std::atan2(p.y, p.x);
  return a < 0 ? a + kTwoPi : a;
}

// The TWA of a hull vertex at a polar angle (either tack).
double TwaOfAngle(double angle) {
  angle = std::fmod(angle, kTwoPi);
  return angle <= kPi ? angle : kTwoPi - angle;
}

}  // namespace

ContinuousPolar::ContinuousPolar(const std::vector<PolarKnot>& knots, double step_rad) {
  Check(knots.size() >= 2, "continuous polar: fewer than two knots");
  Check(step_rad > 0, "continuous polar: step must be positive");
  std::vector<double> angles, speeds;
  for (const PolarKnot& k : knots) {
    Check(k.twa_rad > 0 && k.twa_rad <= kPi + kAngleSlack && k.speed_ms > 0 &&
              std::isfinite(k.speed_ms),
          "continuous polar: knot outside (0, 180] deg or with a speed that is not positive");
    Check(angles.empty() || k.twa_rad > angles.back(),
          "continuous polar: knot angles not strictly increasing");
    angles.push_back(std::min(k.twa_rad, kPi));
    speeds.push_back(k.speed_ms);
  }
  min_twa_ = angles.front();
  max_twa_ = angles.back();
  spline_ = CubicSpline(angles, speeds);

  // The spline sampled on a regular grid plus the knots themselves, on
  // both tacks.
  std::vector<double> samples(angles);
  for (double a = min_twa_ + step_rad; a < max_twa_; a += step_rad) samples.push_back(a);
  std::sort(samples.begin(), samples.end());
  // A grid angle that lands on a knot would give the hull two vertices at
  // one polar angle.
  samples.erase(std::unique(samples.begin(), samples.end(),
                            [](double a, double b) { return b - a < kSameSampleRad; }),
                samples.end());
  std::vector<Point> points;
  points.reserve(2 * samples.size());
  for (double a : samples) {
    double v = std::max(0.0, spline_(a));
    // sin(pi) is not 0 in floating point: dead downwind is on the axis.
    double y = a >= kPi ? 0.0 : v * std::sin(a);
    points.push_back({v * std::cos(a), y});
    points.push_back({v * std::cos(a), -y});
  }
  std::vector<Point> hull = ConvexHull(points);
  Check(hull.size() >= 3, "continuous polar: degenerate hull");
  // Start at the vertex of least polar angle, so that edge angles increase.
  auto first = std::min_element(hull.begin(), hull.end(), [](const Point& a, const Point& b) {
    return PolarAngle(a) < PolarAngle(b);
  });
  std::rotate(hull.begin(), first, hull.end());
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % hull.size()];
    Edge e;
    e.from_rad = PolarAngle(a);
    e.to_rad = i + 1 < hull.size() ? PolarAngle(b) : PolarAngle(b) + kTwoPi;
    double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    double nx = ey / len, ny = -ex / len;
    e.normal_rad = std::atan2(ny, nx);
    e.distance_ms = nx * a.x + ny * a.y;
    e.to_twa_rad = TwaOfAngle(e.to_rad);
    // The hull must enclose the origin: the polar spans upwind and downwind.
    if (!(e.distance_ms > 0 && e.to_rad >= e.from_rad)) {
      throw InternalError("continuous polar: its hull does not enclose the origin (polar from " +
                          std::to_string(units::Degrees(min_twa_)) + " to " +
                          std::to_string(units::Degrees(max_twa_)) + " deg)");
    }
    edges_.push_back(e);
  }
}

double ContinuousPolar::Speed(double twa_rad) const {
  if (twa_rad < min_twa_ - kAngleSlack || twa_rad > max_twa_ + kAngleSlack) {
    throw InternalError("continuous polar: speed asked at " +
                        std::to_string(units::Degrees(twa_rad)) + " deg, outside the polar");
  }
  return spline_(twa_rad);
}

const ContinuousPolar::Edge& ContinuousPolar::EdgeAt(double course_rad) const {
  double c = std::fmod(course_rad, kTwoPi);
  if (c < 0) c += kTwoPi;
  if (c < edges_.front().from_rad) c += kTwoPi;
  auto it = std::upper_bound(edges_.begin(), edges_.end(), c,
                             [](double value, const Edge& e) { return value < e.from_rad; });
  return it == edges_.begin() ? edges_.front() : *(it - 1);
}

double ContinuousPolar::Vmc(double course_rad) const {
  const Edge& e = EdgeAt(course_rad);
  return e.distance_ms / std::cos(course_rad - e.normal_rad);
}

Optimum ContinuousPolar::Beat() const {
  const Edge& e = EdgeAt(0.0);
  return {e.to_twa_rad, Vmc(0.0)};
}

Optimum ContinuousPolar::Run() const {
  const Edge& e = EdgeAt(kPi);
  return {TwaOfAngle(e.from_rad), Vmc(kPi)};
}

double ContinuousPolar::MeanCourseTime() const {
  // On an edge, 1/r(c) = cos(c - normal)/distance, whose integral is exact.
  double integral = 0;
  for (const Edge& e : edges_) {
    for (double shift : {0.0, kTwoPi}) {
      double lo = std::max(e.from_rad, shift), hi = std::min(e.to_rad, shift + kPi);
      if (hi > lo) {
        integral += (std::sin(hi - e.normal_rad) - std::sin(lo - e.normal_rad)) / e.distance_ms;
      }
    }
  }
  return integral / kPi;
}

}  // namespace orc::rating
