#include "pathpace/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/limits.hpp"

namespace pathpace {

namespace {

// Adaptive angle integration stops refining at this depth (panels of 2^-40 of a segment).
constexpr int kMaxAngleDepth = 40;

void require_kb_parameter(double value, const char* name) { require_shape_parameter(value, name); }

}  // namespace

RotationMethod parse_rotation_method(const std::string& name) {
  return parse_named(name, kRotationMethodNames, "rotation method");
}

const char* rotation_method_name(RotationMethod method) { return name_of(method, kRotationMethodNames); }

struct RotationSpline::Jet {
  Quat q, dq;  // unit quaternion and dq/dt
};

RotationSpline::RotationSpline(const std::vector<Quat>& keys, const std::optional<std::vector<double>>& times,
                               const RotationSplineOptions& options)
    : options_(options) {
  const bool closed = options.closed;
  const RotationMethod method = options.method;
  if (keys.size() < 2) fail("a rotation spline needs at least 2 quaternions, got ", keys.size());
  require_kb_parameter(options.tension, "tension");
  require_kb_parameter(options.continuity, "continuity");
  require_kb_parameter(options.bias, "bias");
  if (method != RotationMethod::KochanekBartels && (options.continuity != 0.0 || options.bias != 0.0))
    fail("continuity and bias apply to method='kochanek_bartels' only, got continuity = ", options.continuity,
         ", bias = ", options.bias, " with method='", rotation_method_name(method), "'");
  if ((method == RotationMethod::Slerp || method == RotationMethod::Squad) && options.tension != 0.0)
    fail("tension applies to method='catmull_rom' or 'kochanek_bartels' only, got tension = ", options.tension,
         " with method='", rotation_method_name(method), "'");

  keys_.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) keys_.push_back(checked_unit_quaternion(keys[i], i, "quaternions"));
  make_sign_continuous(keys_);

  const std::size_t n = keys_.size();
  if (times) {
    knots_ = checked_times(*times, n, closed);
  } else {
    knots_ = uniform_knots(closed ? n : n - 1);
  }
  const std::size_t S = knots_.size() - 1;  // segments

  // Q(j), j = 0..S: the key at the start of segment j (Q(S): the end of the last segment).
  // Closed loops end at +-q_0, whichever continues the last key without a sign jump.
  std::vector<Quat> Q(keys_);
  if (closed) {
    seam_sign_ = glm::dot(keys_[n - 1], keys_[0]) < 0.0 ? -1.0 : 1.0;
    Q.push_back(seam_sign_ * keys_[0]);
  }
  std::vector<double> h(S);
  std::vector<Vec3> L(S), r(S);  // L_k = log(Q_k* Q_{k+1}); r_k = 2 L_k / h_k (body rate of the arc)
  for (std::size_t k = 0; k < S; ++k) {
    h[k] = knots_[k + 1] - knots_[k];
    L[k] = quat_log(glm::conjugate(Q[k]) * Q[k + 1]);
    r[k] = 2.0 * L[k] / h[k];
  }

  // Tangents (body frame of Q(j), radians per unit t): out[j] starts segment j, in[j] ends
  // segment j - 1. Unused entries stay zero.
  std::vector<Vec3> out(S + 1, Vec3(0.0)), in(S + 1, Vec3(0.0));
  if (method != RotationMethod::Slerp) {
    const double T = options.tension, C = options.continuity, B = options.bias;
    auto key_tangents = [&](std::size_t j, std::size_t prev_arc, std::size_t next_arc) {
      // The arc r_prev ends at Q(j) and r_next starts there; both are body rates at Q(j).
      const double hp = h[prev_arc], hn = h[next_arc];
      const double wp = hn / (hp + hn), wn = hp / (hp + hn);  // Barry-Goldman time weights
      out[j] = (1.0 - T) * ((1.0 + B) * (1.0 + C) * wp * r[prev_arc] + (1.0 - B) * (1.0 - C) * wn * r[next_arc]);
      in[j] = (1.0 - T) * ((1.0 + B) * (1.0 - C) * wp * r[prev_arc] + (1.0 - B) * (1.0 + C) * wn * r[next_arc]);
    };
    if (closed) {
      for (std::size_t j = 0; j < S; ++j) key_tangents(j, (j + S - 1) % S, j);
      in[S] = in[0];  // Q(S) = +-q_0: the same body frame, the same tangent
    } else if (S == 1) {
      out[0] = in[1] = r[0];  // both ends natural: the slerp itself
    } else {
      for (std::size_t j = 1; j < S; ++j) key_tangents(j, j - 1, j);
      // Natural ends, w_0 = (3 r_0 - w_1) / 2, the neighbour's tangent carried to the end key's
      // body frame through world space: body(Q_a) <- world <- body(Q_b) is rotate(Q_a* Q_b, .).
      out[0] = 0.5 * (3.0 * r[0] - rotate(glm::conjugate(Q[0]) * Q[1], in[1]));
      in[S] = 0.5 * (3.0 * r[S - 1] - rotate(glm::conjugate(Q[S]) * Q[S - 1], out[S - 1]));
    }
  }

  segments_.resize(S);
  for (std::size_t k = 0; k < S; ++k) {
    Segment& seg = segments_[k];
    switch (method) {
      case RotationMethod::Slerp:
        seg.c[0] = Q[k];
        seg.c[1] = Q[k + 1];
        break;
      case RotationMethod::Squad:
        seg.c[0] = Q[k];
        seg.c[1] = Q[k + 1];
        seg.c[2] = Q[k] * quat_exp(0.5 * (0.5 * h[k] * out[k] - L[k]));
        seg.c[3] = Q[k + 1] * quat_exp(0.5 * (L[k] - 0.5 * h[k] * in[k + 1]));
        break;
      case RotationMethod::CatmullRom:
      case RotationMethod::KochanekBartels:
        seg.c[0] = Q[k];
        seg.c[1] = Q[k] * quat_exp(h[k] * out[k] / 6.0);
        seg.c[2] = Q[k + 1] * quat_exp(-h[k] * in[k + 1] / 6.0);
        seg.c[3] = Q[k + 1];
        break;
    }
  }
}

const SpeedIntegral& RotationSpline::angle_table() const {
  // Angle table: the shared speed integral over |omega| per unit u (|omega| h_k), refined until
  // a panel's estimates agree to kAngleTolerance prorated by its width in u (so at most about
  // kAngleTolerance per segment), always split once so a coincidental agreement on a whole
  // segment cannot hide structure.
  std::call_once(angle_table_->built, [this] {
    SpeedIntegralOptions angle_options;
    angle_options.absolute = kAngleTolerance;
    angle_options.min_depth = 1;
    angle_options.max_depth = kMaxAngleDepth;
    angle_options.inverse_relative = kAngleSolveTolerance;
    angle_options.inverse_absolute = kAngleSolveTolerance;
    angle_table_->table = SpeedIntegral(knots_, AngleSpeed{this}, angle_options);
  });
  return angle_table_->table;
}

RotationSpline::Jet RotationSpline::segment_jet(std::size_t k, double u) const {
  const Segment& s = segments_[k];
  const double du = 1.0 / (knots_[k + 1] - knots_[k]);
  const ScalarJet U{u, du};
  QuatJet result;
  switch (options_.method) {
    case RotationMethod::Slerp:
      result = slerp_jet(constant_jet(s.c[0]), constant_jet(s.c[1]), U);
      break;
    case RotationMethod::Squad: {
      // squad(u) = slerp(slerp(q_k, q_{k+1}, u), slerp(a_k, b_k, u), 2u(1 - u))
      const QuatJet outer = slerp_jet(constant_jet(s.c[0]), constant_jet(s.c[1]), U);
      const QuatJet inner = slerp_jet(constant_jet(s.c[2]), constant_jet(s.c[3]), U);
      result = slerp_jet(outer, inner, {2.0 * u * (1.0 - u), (2.0 - 4.0 * u) * du});
      break;
    }
    case RotationMethod::CatmullRom:
    case RotationMethod::KochanekBartels: {
      // De Casteljau: three levels of slerps at the same u.
      const QuatJet a0 = slerp_jet(constant_jet(s.c[0]), constant_jet(s.c[1]), U);
      const QuatJet a1 = slerp_jet(constant_jet(s.c[1]), constant_jet(s.c[2]), U);
      const QuatJet a2 = slerp_jet(constant_jet(s.c[2]), constant_jet(s.c[3]), U);
      result = slerp_jet(slerp_jet(a0, a1, U), slerp_jet(a1, a2, U), U);
      break;
    }
  }
  // Products of unit quaternions drift from unit length only by roundoff; renormalize and keep
  // the derivative tangent to the sphere (q . q' = 0).
  const double norm = glm::length(result.q);
  const Quat q = result.q / norm;
  const Quat dq = result.dq / norm;
  return {q, dq - glm::dot(dq, q) * q};
}

RotationSpline::Locus RotationSpline::locate(double t) const {
  if (std::isnan(t)) fail("parameter must not be NaN");
  const double begin = t_begin(), end = t_end();
  Locus locus{0, 0.0, false, 1.0, 0};
  if (t < begin || t > end) {
    if (!closed()) {
      locus.held = true;
      locus.segment = t < begin ? 0 : segments_.size() - 1;
      locus.u = t < begin ? 0.0 : 1.0;
      return locus;
    }
    if (!std::isfinite(t)) fail("parameter must be finite for a closed rotation spline, got ", t);
    // The period count stays a double: at t = 1e300 it is 5e299, far beyond any integer type (a
    // conversion to long was UB). Where t - t_begin overflows (t near DBL_MAX, t_begin < 0) the count
    // is inf and t lands on a domain end: still a unit quaternion, and an infinite angle.
    const double period = end - begin;
    const double periods = std::floor((t - begin) / period);
    t -= periods * period;
    t = std::min(std::max(t, begin), end);
    locus.periods = periods;
    // Odd counts run from -q_0; every double beyond 2^53 is even, so the parity stays exact.
    if (seam_sign_ < 0.0 && std::fmod(periods, 2.0) != 0.0) locus.sign = -1.0;
  }
  const auto it = std::upper_bound(knots_.begin() + 1, knots_.end() - 1, t);
  locus.segment = static_cast<std::size_t>(it - (knots_.begin() + 1));
  locus.u = (t - knots_[locus.segment]) / (knots_[locus.segment + 1] - knots_[locus.segment]);
  return locus;
}

Quat RotationSpline::evaluate(double t) const {
  const Locus l = locate(t);
  return l.sign * segment_jet(l.segment, l.u).q;
}

Vec3 RotationSpline::angular_velocity(double t) const {
  const Locus l = locate(t);
  if (l.held) return Vec3(0.0);
  const Jet j = segment_jet(l.segment, l.u);
  return angular_velocity_from_derivative(j.q, j.dq);
}

void RotationSpline::evaluate_many(const double* t, std::size_t count, double* out) const {
  for (std::size_t i = 0; i < count; ++i) {
    const Quat q = evaluate(t[i]);
    out[4 * i] = q.w;
    out[4 * i + 1] = q.x;
    out[4 * i + 2] = q.y;
    out[4 * i + 3] = q.z;
  }
}

void RotationSpline::angular_velocity_many(const double* t, std::size_t count, double* out) const {
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 w = angular_velocity(t[i]);
    out[3 * i] = w.x;
    out[3 * i + 1] = w.y;
    out[3 * i + 2] = w.z;
  }
}

double RotationSpline::speed(std::size_t k, double u) const {
  const Jet j = segment_jet(k, u);
  return glm::length(angular_velocity_from_derivative(j.q, j.dq));
}

double RotationSpline::AngleSpeed::operator()(std::size_t k, double u) const {
  return spline->speed(k, u) * (spline->knots_[k + 1] - spline->knots_[k]);
}

double RotationSpline::angle(double t, SpeedIntegralHint& hint) const {
  const Locus l = locate(t);
  const double inside = knots_[l.segment] + l.u * (knots_[l.segment + 1] - knots_[l.segment]);
  const double whole = l.periods == 0.0 ? 0.0 : l.periods * total_angle();  // 0 * inf periods: no turn at all
  return angle_table().integral(inside, AngleSpeed{this}, hint) + (std::isnan(whole) ? 0.0 : whole);
}

double RotationSpline::angle(double t) const {
  SpeedIntegralHint hint;
  return angle(t, hint);
}

double RotationSpline::parameter_at_angle(double a, SpeedIntegralHint& hint) const {
  if (std::isnan(a)) fail("angle must not be NaN");
  const double total = total_angle();
  if (!closed()) return angle_table().locate(std::min(std::max(a, 0.0), total), AngleSpeed{this}, hint).parameter;
  if (!std::isfinite(a)) fail("angle must be finite for a closed rotation spline, got ", a);
  if (total == 0.0) return t_begin();
  const double periods = std::floor(a / total);
  const double rest = std::min(std::max(a - periods * total, 0.0), total);
  return angle_table().locate(rest, AngleSpeed{this}, hint).parameter + periods * (t_end() - t_begin());
}

double RotationSpline::parameter_at_angle(double a) const {
  SpeedIntegralHint hint;
  return parameter_at_angle(a, hint);
}

void RotationSpline::angle_many(const double* t, std::size_t count, double* out) const {
  SpeedIntegralHint hint;
  for (std::size_t i = 0; i < count; ++i) out[i] = angle(t[i], hint);
}

void RotationSpline::parameter_at_angle_many(const double* a, std::size_t count, double* out) const {
  SpeedIntegralHint hint;
  for (std::size_t i = 0; i < count; ++i) out[i] = parameter_at_angle(a[i], hint);
}

}  // namespace pathpace
