#include "pathpace/motion_path.hpp"

#include <cmath>
#include <glm/geometric.hpp>

#include "pathpace/errors.hpp"

namespace pathpace {

MotionPath::MotionPath(PiecewiseCubic curve, Timing timing, double tolerance)
    : arc_length_(std::move(curve), tolerance), timing_(std::move(timing)) {
  const PiecewiseCubic& c = arc_length_.curve();
  stationary_speed_ = kStationarySpeedFraction * arc_length_.length() / (c.t_end() - c.t_begin());
}

MotionSample MotionPath::sample(double frame) const {
  ArcLengthHint hint;
  return sample(frame, hint);
}

MotionSample MotionPath::sample(double frame, ArcLengthHint& hint) const {
  MotionSample out;
  out.frame = frame;
  const double length = arc_length_.length();
  out.distance = length * timing_.fraction(frame);  // s = L phi
  out.speed = length * timing_.rate(frame);         // s' = L phi'
  const double s_second = length * timing_.acceleration(frame);
  const ArcLengthLocation where = arc_length_.locate(out.distance, hint);
  out.parameter = where.parameter;

  const PiecewiseCubic& curve = arc_length_.curve();
  out.position = curve.evaluate_segment(where.segment, where.u, 0);
  const Point d1 = curve.evaluate_segment(where.segment, where.u, 1);
  const Point d2 = curve.evaluate_segment(where.segment, where.u, 2);
  const double sigma = glm::length(d1);
  if (sigma > stationary_speed_) {
    // dP/df = T s';  d2P/df2 = T s'' + (P'' - (P''.T) T) s'^2 / sigma^2.
    const Point tangent = d1 / sigma;
    out.velocity = tangent * out.speed;
    const Point normal_part = d2 - glm::dot(d2, tangent) * tangent;
    out.acceleration = tangent * s_second + normal_part * (out.speed * out.speed / (sigma * sigma));
  } else {
    // At rest in t: the tangent's limit is along P'' (P' ~ P'' dt); if that vanishes too the
    // direction is undefined and velocity / acceleration are reported as zero.
    const double curvature_speed = glm::length(d2);
    if (curvature_speed > 0.0) {
      const Point tangent = d2 / curvature_speed;
      out.velocity = tangent * out.speed;
      out.acceleration = tangent * s_second;
    }
  }
  return out;
}

int MotionPath::width(MotionQuantity quantity) const {
  switch (quantity) {
    case MotionQuantity::Position:
    case MotionQuantity::Velocity:
    case MotionQuantity::Acceleration:
      return dimension();
    default:
      return 1;
  }
}

void MotionPath::sample_many(const double* frames, std::size_t count, MotionQuantity quantity, double* out) const {
  ArcLengthHint hint;
  const int w = width(quantity);
  for (std::size_t i = 0; i < count; ++i) {
    if (quantity == MotionQuantity::Distance) {
      // No inverse needed: s = L phi.
      out[i] = arc_length_.length() * timing_.fraction(frames[i]);
      continue;
    }
    if (quantity == MotionQuantity::Speed) {
      out[i] = arc_length_.length() * timing_.rate(frames[i]);
      continue;
    }
    const MotionSample s = sample(frames[i], hint);
    double* row = out + i * static_cast<std::size_t>(w);
    switch (quantity) {
      case MotionQuantity::Parameter:
        row[0] = s.parameter;
        break;
      case MotionQuantity::Position:
        for (int d = 0; d < w; ++d) row[d] = s.position[d];
        break;
      case MotionQuantity::Velocity:
        for (int d = 0; d < w; ++d) row[d] = s.velocity[d];
        break;
      case MotionQuantity::Acceleration:
        for (int d = 0; d < w; ++d) row[d] = s.acceleration[d];
        break;
      default:
        break;
    }
  }
}

}  // namespace pathpace
