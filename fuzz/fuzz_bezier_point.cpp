// bezier_point / bezier_points: one Bezier curve of any degree (up to kMaxPoints controls) by de
// Casteljau, any derivative, any parameter.
//
// Promised when the call does not throw: bezier_points agrees with bezier_point; B(0) = b0 and
// B(1) = b_n; at ordinary inputs values are finite and, for u in [0, 1], inside the controls'
// bounding box; a derivative above the degree is zero.
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/bezier.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const int dimension = 1 + static_cast<int>(in.index(4));
  const std::vector<Point> controls = in.points(in.size(0, kMaxPoints), dimension);
  const int derivative = static_cast<int>(in.index(8)) - 1;  // -1 .. 6
  std::vector<double> u = in.numbers(in.size(0, 16));
  for (double& value : u)
    if (in.flag()) value = std::fabs(std::fmod(value, 1.0));  // mostly inside [0, 1]
  u.push_back(0.0);
  u.push_back(1.0);
  trace("dimension", dimension);
  trace("controls", controls, dimension);
  trace("derivative", derivative);
  trace("u", u);
  const bool ordinary = ordinary_points(controls);
  const double scale = extent(controls);
  const std::size_t degree = controls.empty() ? 0 : controls.size() - 1;

  std::vector<double> many(u.size() * dimension);
  bool many_threw = false;
  try {
    bezier_points(controls, dimension, u.data(), u.size(), derivative, many.data());
  } catch (const std::invalid_argument&) {
    many_threw = true;
  }
  bool single_threw = false;
  for (std::size_t i = 0; i < u.size(); ++i) {
    Point p;
    try {
      p = bezier_point(controls, u[i], derivative);
    } catch (const std::invalid_argument&) {
      single_threw = true;
      continue;
    }
    if (!many_threw)
      for (int d = 0; d < dimension; ++d)
        check(many[i * dimension + d] == p[d] || (std::isnan(many[i * dimension + d]) && std::isnan(p[d])),
              "bezier_points agrees with bezier_point", many[i * dimension + d], p[d]);
    if (!ordinary) continue;
    if (derivative == 0 && u[i] == 0.0)
      check(max_abs_difference(p, controls.front()) == 0.0, "B(0) = b0", p.x, controls.front().x);
    if (derivative == 0 && u[i] == 1.0)
      check(max_abs_difference(p, controls.back()) <= 1e-12 * scale, "B(1) = b_n", p.x, controls.back().x);
    if (static_cast<std::size_t>(derivative) > degree)
      check(max_abs_difference(p, Point(0.0)) == 0.0, "derivatives above the degree vanish", derivative);
    if (u[i] >= 0.0 && u[i] <= 1.0) {
      check(finite(p), "finite inside [0, 1]", u[i]);
      if (derivative == 0)
        for (int d = 0; d < dimension; ++d) {
          double lo = controls[0][d], hi = controls[0][d];
          for (const Point& c : controls) lo = std::fmin(lo, c[d]), hi = std::fmax(hi, c[d]);
          check(p[d] >= lo - 1e-12 * scale && p[d] <= hi + 1e-12 * scale, "inside the controls' box", u[i], p[d]);
        }
    }
  }
  // Both check the controls the same way, so they refuse the same calls.
  if (!single_threw) check(!many_threw, "bezier_points throws only where bezier_point does");
  return 0;
}
