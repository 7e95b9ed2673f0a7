// Quaternion rotations and rotation splines: orientation keys interpolated over time.
//
// The quaternion operations themselves (convention, exp / log, slerp, conversions, sign
// continuity) live in quaternion.hpp; this header builds the splines on them.
//
// Angular velocity is in the WORLD frame (the space the rotated vectors live in; for a Blender
// object, its parent space): for a unit q(t),
//     q' = 1/2 omega q          omega = 2 vec(q' q*)        radians per unit t,
// and the body-frame angular velocity is q* omega q = 2 vec(q* q').
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "pathpace/names.hpp"
#include "pathpace/quaternion.hpp"
#include "pathpace/speed_integral.hpp"

namespace pathpace {

// Bound on the error of the accumulated rotation angle over one segment (radians): the
// adaptive Gauss-Legendre integration of |omega| refines panels until their estimates agree
// to this, prorated by panel width.
constexpr double kAngleTolerance = 1e-11;

// parameter_at_angle stops when the angle at the returned parameter is within this many
// radians (relative to 1 + total_angle()) of the requested angle.
constexpr double kAngleSolveTolerance = 1e-13;

enum class RotationMethod {
  Slerp,            // piecewise slerp: C0, constant angular velocity within each segment
  Squad,            // Shoemake's spherical quadrangle, inner quaternions from the tangents: C1
  CatmullRom,       // Hermite -> Bezier control quaternions, De Casteljau of slerps: C1
  KochanekBartels,  // the same with tension / continuity / bias tangents (C1 when continuity = 0)
};

// The option names, in the order the UI lists them.
inline constexpr Named<RotationMethod> kRotationMethodNames[] = {{RotationMethod::Slerp, "slerp"},
                                                                 {RotationMethod::Squad, "squad"},
                                                                 {RotationMethod::CatmullRom, "catmull_rom"},
                                                                 {RotationMethod::KochanekBartels, "kochanek_bartels"}};

// Parses "slerp" / "squad" / "catmull_rom" / "kochanek_bartels"; throws naming the value.
RotationMethod parse_rotation_method(const std::string& name);
const char* rotation_method_name(RotationMethod method);

struct RotationSplineOptions {
  RotationMethod method = RotationMethod::Slerp;
  bool closed = false;      // cyclic: after the last key the spline returns to the first
  double tension = 0.0;     // catmull_rom, kochanek_bartels: tangents scaled by (1 - tension)
  double continuity = 0.0;  // kochanek_bartels only: != 0 makes incoming and outgoing tangents differ
  double bias = 0.0;        // kochanek_bartels only: weights the incoming (> 0) or outgoing (< 0) arc
};

// A rotation spline through key orientations at key times.
//
// Keys are normalized and made sign-continuous (keys()[i] . keys()[i+1] >= 0), so every
// segment follows the shorter arc between its keys. Times: one per key (closed: one more, the
// time back at the first key), strictly increasing; default 0, 1, 2, ...
//
// Tangents are angular velocities (rad per unit t) at the keys. With arc rates
// r_k = 2 log(q_k* q_{k+1}) / h_k (the constant body angular velocity of the slerp from q_k to
// q_{k+1}, h_k = t_{k+1} - t_k), the Catmull-Rom tangent at key i is the Barry-Goldman weighting
// that the Euclidean Catmull-Rom uses for uneven knots,
//     w_i = (h_i r_{i-1} + h_{i-1} r_i) / (h_{i-1} + h_i)          (body frame of q_i),
// and Kochanek-Bartels (Kochanek & Bartels 1984) scales the two arcs of the outgoing and the
// incoming tangent by (1-T)(1+B)(1+C), (1-T)(1-B)(1-C) and (1-T)(1+B)(1-C), (1-T)(1-B)(1+C), with
// the same time weights in place of KB's 1/2 (identical for uniform times). Open ends are
// "natural" as in catmull_rom.hpp, with the neighbour's tangent taken to the end key's frame
// through world space: w_0 = (3 r_0 - w_1) / 2; a single segment is then exactly the slerp.
//
// Segment shapes (u = (t - t_k) / h_k):
//   slerp        slerp(q_k, q_{k+1}, u)
//   catmull_rom, kochanek_bartels: the cubic Bezier on the sphere by De Casteljau's construction
//                from slerps (Shoemake 1985) over b0 = q_k, b1 = q_k exp(h_k w_k^out / 6),
//                b2 = q_{k+1} exp(-h_k w_{k+1}^in / 6), b3 = q_{k+1}; its derivative at u = 0 is
//                3 b0 log(b0* b1) per unit u, so its angular velocity at the keys is exactly w (C1 in t).
//   squad        squad(u) = slerp(slerp(q_k, q_{k+1}, u), slerp(a_k, b_k, u), 2u(1-u)) (Shoemake
//                1987) with a_k = q_k exp((h_k w_k^out / 2 - L_k) / 2),
//                b_k = q_{k+1} exp((L_k - h_k w_{k+1}^in / 2) / 2), L_k = log(q_k* q_{k+1}); for
//                uniform times this is Shoemake's s_i = q_i exp(-(log(q_i* q_{i+1}) + log(q_i* q_{i-1})) / 4),
//                for uneven times each side gets its own inner quaternion so the spline stays C1 in t.
//
// Outside the domain an open spline holds its end orientation (angular velocity zero); a closed
// one repeats, continuously: if the loop ends at -q_0 (same rotation, other sign) each further
// period is negated, so q(t) never jumps.
class RotationSpline {
 public:
  RotationSpline(const std::vector<Quat>& keys, const std::optional<std::vector<double>>& times,
                 const RotationSplineOptions& options = {});

  const std::vector<Quat>& keys() const { return keys_; }
  const std::vector<double>& knots() const { return knots_; }
  const RotationSplineOptions& options() const { return options_; }
  bool closed() const { return options_.closed; }
  std::size_t segment_count() const { return knots_.size() - 1; }
  double t_begin() const { return knots_.front(); }
  double t_end() const { return knots_.back(); }

  // Unit quaternion at t.
  Quat evaluate(double t) const;
  // World-frame angular velocity at t (radians per unit t).
  Vec3 angular_velocity(double t) const;
  // Bulk forms: `out` receives count rows of 4 (w, x, y, z) or 3 (x, y, z) doubles.
  void evaluate_many(const double* t, std::size_t count, double* out) const;
  void angular_velocity_many(const double* t, std::size_t count, double* out) const;

  // Accumulated rotation angle a(t) = integral from t_begin to t of |omega| dt (radians):
  // non-decreasing; open splines hold a(t_end) beyond the end; closed ones add total_angle()
  // per period.
  // (At |t| near 1e308 a closed spline's angle exceeds double precision and is +-inf, never NaN.)
  double angle(double t) const;
  // (SpeedIntegral over |omega|, shared with ArcLength; the hinted forms continue from the
  // previous query, so sorted bulk queries search in O(1).)
  double angle(double t, SpeedIntegralHint& hint) const;
  double total_angle() const { return angle_table().total(); }
  // A parameter t with angle(t) = a. Open splines clamp a to [0, total_angle()]; closed ones
  // continue periodically. Where the rotation pauses (angle constant over a stretch) the start of
  // the stretch is returned; the orientation is the same over the whole stretch.
  double parameter_at_angle(double a) const;
  double parameter_at_angle(double a, SpeedIntegralHint& hint) const;
  void angle_many(const double* t, std::size_t count, double* out) const;
  void parameter_at_angle_many(const double* a, std::size_t count, double* out) const;

 private:
  struct Segment {
    Quat c[4];  // slerp: q_k, q_{k+1}; squad: q_k, q_{k+1}, a_k, b_k; Bezier: b0, b1, b2, b3
  };
  struct Jet;     // a quaternion and its derivative with respect to t
  struct Locus {  // where a parameter falls
    std::size_t segment;
    double u;
    bool held;       // outside an open spline's domain: end orientation held, omega = 0
    double sign;     // closed: -1 on periods that run from -q_0
    double periods;  // closed: whole periods between t_begin and t (a double: 1e300 / period fits no integer)
  };

  Locus locate(double t) const;
  Jet segment_jet(std::size_t k, double u) const;
  double speed(std::size_t k, double u) const;  // |omega| at u of segment k
  struct AngleSpeed {                           // the speed integral's integrand: |omega| h_k, per unit u of segment k
    const RotationSpline* spline;
    double operator()(std::size_t k, double u) const;
  };

  std::vector<Quat> keys_;
  std::vector<double> knots_;
  RotationSplineOptions options_;
  std::vector<Segment> segments_;
  double seam_sign_ = 1.0;  // closed: +1 if the loop ends at q_0, -1 if at -q_0

  // The accumulated-angle table, built on the first angle query: it costs ~250 us per segment of
  // large random rotations (~20 panels of 20 De Casteljau evaluations), which evaluation alone
  // never needs (a 10^6-key spline took ~130 s to construct with it built eagerly). Shared by
  // copies (it depends only on the keys, times and options, which copies share); std::call_once
  // makes the first build safe when bulk queries run without the GIL.
  struct LazyAngleTable {
    std::once_flag built;
    SpeedIntegral table;
  };
  const SpeedIntegral& angle_table() const;
  std::shared_ptr<LazyAngleTable> angle_table_ = std::make_shared<LazyAngleTable>();
};

}  // namespace pathpace
