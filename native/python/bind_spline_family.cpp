// Bindings of the rest of the spline family: Hermite, Kochanek-Bartels, Bezier (paths and single
// curves of any degree), uniform cubic B-splines, monotone cubics. Each builder returns the
// PiecewiseCubic bound in bind_splines.cpp. Marshalling only: the math is in native/src.
#include <pybind11/stl.h>

#include "convert.hpp"
#include "pathpace/bezier.hpp"
#include "pathpace/bspline.hpp"
#include "pathpace/hermite.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/monotone.hpp"

namespace pathpace::python {

namespace {

// A float (one value for every key) or a 1-D array (one per key) as a vector.
std::vector<double> per_key_values(const DoubleArray& array, const char* name) {
  if (array.ndim() > 1) fail(name, " must be a float or have shape (N,), got ", shape_string(array));
  return std::vector<double>(array.data(), array.data() + array.size());
}

}  // namespace

void bind_spline_family(py::module_& m) {
  m.def(
      "hermite",
      [](const DoubleArray& points, const DoubleArray& tangents, const std::optional<DoubleArray>& times, bool closed) {
        const PointArray p = points_from_array(points);
        if (tangents.ndim() != points.ndim() || (tangents.ndim() == 2 && tangents.shape(1) != points.shape(1)))
          fail("tangents must have the shape of points ", shape_string(points), ", got ", shape_string(tangents));
        const PointArray t = points_from_array(tangents, "tangents");
        return hermite(p.points, t.points, p.dimension, optional_times(times), closed);
      },
      py::arg("points"), py::arg("tangents"), py::arg("times") = py::none(), py::arg("closed") = false,
      "C1 Hermite curve through points (N, D) or (N,) with derivatives dP/dt tangents (same shape) at the "
      "knots: times (N,), (N + 1,) when closed, or uniform 0..N-1 (closed 0..N).");

  m.def(
      "kochanek_bartels",
      [](const DoubleArray& points, const std::optional<DoubleArray>& times, const DoubleArray& tension,
         const DoubleArray& continuity, const DoubleArray& bias, std::optional<double> alpha, bool closed) {
        const PointArray p = points_from_array(points);
        KochanekBartelsOptions options;
        options.tension = per_key_values(tension, "tension");
        options.continuity = per_key_values(continuity, "continuity");
        options.bias = per_key_values(bias, "bias");
        options.alpha = alpha;
        options.closed = closed;
        return kochanek_bartels(p.points, p.dimension, optional_times(times), options);
      },
      py::arg("points"), py::arg("times") = py::none(), py::arg("tension") = 0.0, py::arg("continuity") = 0.0,
      py::arg("bias") = 0.0, py::arg("alpha") = py::none(), py::arg("closed") = false,
      "Kochanek-Bartels (TCB) curve through points (N, D) or (N,). tension, continuity, bias: float or (N,). "
      "Knots: times (N,), (N + 1,) when closed, or from alpha (None: 0.5; with times: ValueError). T = C = B = 0 "
      "is catmull_rom; open ends natural.");

  m.def(
      "bezier_path",
      [](const DoubleArray& control_points, const std::optional<DoubleArray>& times, bool closed) {
        const PointArray c = points_from_array(control_points, "control_points");
        return bezier_path(c.points, c.dimension, optional_times(times), closed);
      },
      py::arg("control_points"), py::arg("times") = py::none(), py::arg("closed") = false,
      "Piecewise cubic Bezier path from control points (3k + 1, D) in Blender's order a0 r0 l1 a1 ... l_k a_k "
      "((3k, D) closed, ending with a0's left handle). Knots: times (k + 1,) or 0..k.");

  m.def(
      "bezier_point",
      [](const DoubleArray& control_points, const py::object& u, int derivative) {
        const PointArray c = points_from_array(control_points, "control_points");
        return bulk(u, c.dimension, [&](const double* in, std::size_t count, double* out) {
          bezier_points(c.points, c.dimension, in, count, derivative, out);
        });
      },
      py::arg("control_points"), py::arg("u"), py::arg("derivative") = 0,
      "Point (or derivative >= 0 with respect to u) of the single Bezier curve of degree n = len(control_points) "
      "- 1, by de Casteljau. control_points (n + 1, D) or (n + 1,); u float -> (D,), array S -> S + (D,), "
      "float64; the GIL is released.");

  m.def(
      "uniform_bspline",
      [](const DoubleArray& control_points, bool closed) {
        const PointArray c = points_from_array(control_points, "control_points");
        return uniform_bspline(c.points, c.dimension, closed);
      },
      py::arg("control_points"), py::arg("closed") = false,
      "Uniform cubic B-spline (approximating, C2) of control points (N, D) or (N,): N - 3 segments over knots "
      "0..N-3 (N >= 4), or closed: N segments over 0..N (N >= 3).");

  m.def(
      "monotone_cubic",
      [](const DoubleArray& values, const DoubleArray& times, const std::string& method) {
        const PointArray v = points_from_array(values, "values");
        return monotone_cubic(v.points, v.dimension, vector_from_array(times, "times"), parse_monotone_method(method));
      },
      py::arg("values"), py::arg("times"), py::arg("method") = "steffen",
      "Monotone (never overshooting) C1 cubic through 1-D values (N,) at times (N,). method: 'steffen' or "
      "'pchip' (as scipy.interpolate.PchipInterpolator).");
}

}  // namespace pathpace::python
