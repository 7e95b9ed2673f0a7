// RotationSpline on arbitrary keys, times and options (every method, open and closed, any
// tension / continuity / bias): evaluate, angular_velocity, angle, parameter_at_angle and their
// bulk forms.
//
// Promised when the constructor does not throw: the stored keys are unit and sign-continuous;
// evaluate gives a unit quaternion at every finite t, the key orientation at each knot (up to
// sign) and agrees with evaluate_many; at ordinary options the angular velocity is finite; the
// accumulated angle starts at 0 and never decreases; parameter_at_angle stays in an open
// spline's domain and inverts angle to kAngleSolveTolerance.
#include <algorithm>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/rotation.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const std::size_t n = in.size(0, kMaxPoints);
  std::vector<Point> raw = in.points(n, 4);
  RotationSplineOptions options;
  options.method = static_cast<RotationMethod>(in.index(4));
  options.closed = in.flag();
  if (in.flag()) options.tension = in.number();
  if (in.flag()) options.continuity = in.number();
  if (in.flag()) options.bias = in.number();
  std::optional<std::vector<double>> times;
  if (in.flag()) times = in.times(options.closed ? n + 1 : n);
  trace("keys (w, x, y, z)", raw, 4);
  trace("method (0 slerp, 1 squad, 2 catmull_rom, 3 kochanek_bartels)", static_cast<int>(options.method));
  trace("closed", options.closed);
  trace("tension", options.tension);
  trace("continuity", options.continuity);
  trace("bias", options.bias);
  trace("times", times);
  const bool ordinary = ordinary_values({options.tension, options.continuity, options.bias}) &&
                        std::fabs(options.tension) <= 1e3 && std::fabs(options.continuity) <= 1e3 &&
                        std::fabs(options.bias) <= 1e3 && (!times || ordinary_values(*times));
  std::vector<Quat> keys;
  for (const Point& p : raw) keys.emplace_back(p.x, p.y, p.z, p.w);
  std::optional<RotationSpline> spline;
  try {
    spline.emplace(keys, times, options);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const auto& stored = spline->keys();
  for (std::size_t i = 0; i < stored.size(); ++i) {
    check(std::fabs(glm::length(stored[i]) - 1.0) <= 1e-12, "stored keys unit", glm::length(stored[i]));
    if (i > 0) check(glm::dot(stored[i - 1], stored[i]) >= 0.0, "stored keys sign-continuous", i);
  }
  const auto& knots = spline->knots();
  // At ordinary times and options. Open (issue 15, reported by helper H): closed kochanek_bartels
  // keys [[180.15625, -0, -0.015625, -0.015625], [-0.015625 x4] x2], t = c = b = -0.015625, times
  // [-0.015625, 0, 1e300, 2e300] end 1.73 rad from key 0 (intervals 1e300 / 0.015625 apart).
  for (std::size_t i = 0; ordinary && i < knots.size(); ++i) {
    const Quat q = spline->evaluate(knots[i]);
    const double angle = rotation_angle_between(q, stored[i % stored.size()]);
    check(angle <= 1e-6, "the key orientation at its knot", static_cast<double>(i), angle);
  }

  const double t0 = spline->t_begin(), t1 = spline->t_end();
  std::vector<double> t = in.numbers(in.size(0, 24));
  for (double& value : t)
    if (in.byte() % 4 != 0) value = t0 + (t1 - t0) * (in.byte() / 240.0 - 0.03);
  t.erase(std::remove_if(t.begin(), t.end(), [](double v) { return !std::isfinite(v); }), t.end());
  std::sort(t.begin(), t.end());
  std::vector<double> many(4 * t.size()), omega(3 * t.size()), angles(t.size());
  spline->evaluate_many(t.data(), t.size(), many.data());
  spline->angular_velocity_many(t.data(), t.size(), omega.data());
  spline->angle_many(t.data(), t.size(), angles.data());
  double previous = -std::numeric_limits<double>::infinity();  // closed: negative before t_begin
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Quat q = spline->evaluate(t[i]);
    check(std::fabs(glm::length(q) - 1.0) <= 1e-9, "unit quaternions", t[i], glm::length(q));
    const double row[4] = {q.w, q.x, q.y, q.z};
    for (int c = 0; c < 4; ++c) check(same(many[4 * i + c], row[c]), "evaluate_many agrees", many[4 * i + c], row[c]);
    const Vec3 w = spline->angular_velocity(t[i]);
    if (ordinary && std::fabs(t[i]) <= 1e100)
      check(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z), "finite angular velocity", t[i]);
    const double a = spline->angle(t[i]);
    check(same(a, angles[i]), "angle_many agrees", angles[i], a);
    if (ordinary) {
      // Closed: the angle grows with the period count and passes DBL_MAX near |t| = 1e308 (+-inf).
      if (std::fabs(t[i]) <= 1e100) check(std::isfinite(a), "finite angle", t[i], a);
      const double slack = std::isfinite(previous) ? 1e-12 * (1.0 + std::fabs(previous)) : 0.0;
      check(!std::isnan(a) && a >= previous - slack, "angle non-decreasing", previous, a);
      previous = a;
    }
  }
  if (!ordinary) return 0;
  check(spline->angle(t0) == 0.0, "angle(t_begin) = 0", spline->angle(t0));
  const double total = spline->total_angle();
  check(std::isfinite(total) && total >= 0.0, "finite total angle", total);
  for (std::size_t i = 0, count = in.size(0, 16); i < count; ++i) {
    const double a = total * (in.byte() / 240.0 - 0.03);
    const double p = spline->parameter_at_angle(a);
    if (!spline->closed()) {
      check(p >= t0 && p <= t1, "parameter_at_angle in the domain", a, p);
      const double target = std::clamp(a, 0.0, total);
      check(std::fabs(spline->angle(p) - target) <= 1e-9 * (1.0 + total), "angle(parameter_at_angle(a)) = a",
            spline->angle(p), target);
    }
  }
  return 0;
}
