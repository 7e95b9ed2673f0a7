// Bindings of the quaternion <-> continuous Euler conversion (bulk).
#include "convert.hpp"
#include "pathpace/euler.hpp"

namespace pathpace::python {

namespace {

std::vector<glm::dquat> quaternions_from_array(const DoubleArray& array) {
  if (array.ndim() != 2 || array.shape(1) != 4)
    fail("quaternions must have shape (M, 4) in (w, x, y, z) order, got ", shape_string(array));
  const double* d = array.data();
  std::vector<glm::dquat> q(static_cast<std::size_t>(array.shape(0)));
  for (std::size_t n = 0; n < q.size(); ++n) q[n] = glm::dquat(d[4 * n], d[4 * n + 1], d[4 * n + 2], d[4 * n + 3]);
  return q;
}

}  // namespace

void bind_euler(py::module_& m) {
  m.def(
      "quaternions_to_euler",
      [](const DoubleArray& quaternions, const std::string& order, const DoubleArray& reference) {
        const auto q = quaternions_from_array(quaternions);
        const Point ref = point_from_array(reference, 3, "reference");
        std::vector<glm::dvec3> angles;
        {
          py::gil_scoped_release release;
          angles = quaternions_to_euler(q, order, glm::dvec3(ref));
        }
        py::array_t<double> out({static_cast<py::ssize_t>(angles.size()), py::ssize_t{3}});
        double* data = out.mutable_data();
        for (std::size_t n = 0; n < angles.size(); ++n)
          for (int c = 0; c < 3; ++c) data[3 * n + c] = angles[n][c];
        return out;
      },
      py::arg("quaternions"), py::arg("order"), py::arg("reference"),
      "Euler angles (M, 3) in radians, (X, Y, Z) components as Blender's rotation_euler stores them, of "
      "quaternions (M, 4) (w, x, y, z) for a Blender Euler order ('XYZ' rotates about X first). Continuous: "
      "no sample differs from the previous (the first from reference, shape (3,)) by a whole turn.");
  m.def(
      "euler_to_quaternions",
      [](const DoubleArray& angles, const std::string& order) {
        if (angles.ndim() != 2 || angles.shape(1) != 3)
          fail("angles must have shape (M, 3), got ", shape_string(angles));
        parse_euler_order(order);  // an unknown order fails here, with the GIL held
        const double* d = angles.data();
        const py::ssize_t count = angles.shape(0);
        py::array_t<double> out({count, py::ssize_t{4}});
        double* data = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t n = 0; n < count; ++n) {
            const glm::dquat q = euler_to_quaternion(glm::dvec3(d[3 * n], d[3 * n + 1], d[3 * n + 2]), order);
            data[4 * n] = q.w, data[4 * n + 1] = q.x, data[4 * n + 2] = q.y, data[4 * n + 3] = q.z;
          }
        }
        return out;
      },
      py::arg("angles"), py::arg("order"),
      "Quaternions (M, 4) (w, x, y, z) of Euler angles (M, 3) ((X, Y, Z) components, radians) in a Blender order.");
}

}  // namespace pathpace::python
