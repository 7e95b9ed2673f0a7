// path_frames over a fuzzed 3-D curve, or over a motion path (the curve with a constant or eased
// timing), with every frame mode, axis pair, world up, bank, bank smoothing and minimal-twist
// step count; and MotionPath::sample_many for every quantity.
//
// Promised when the call does not throw: one quaternion per sample, each unit, the first with
// w >= 0, consecutive ones with a non-negative dot product; on the curve, where the tangent is
// well defined the local forward axis is carried onto it (bank turns about it and does not
// move it); motion path samples are finite with distances in [0, length].
#include <algorithm>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/catmull_rom.hpp"
#include "pathpace/frames.hpp"
#include "pathpace/motion_path.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

namespace {

void check_orientations(const std::vector<Quat>& q, std::size_t count) {
  check(q.size() == count, "one orientation per sample", static_cast<double>(q.size()), static_cast<double>(count));
  for (std::size_t i = 0; i < q.size(); ++i) {
    check(std::fabs(glm::length(q[i]) - 1.0) <= 1e-9, "unit orientations", static_cast<double>(i), glm::length(q[i]));
    if (i == 0) check(q[0].w >= 0.0, "first orientation w >= 0", q[0].w);
    if (i > 0) check(glm::dot(q[i - 1], q[i]) >= 0.0, "orientations sign-continuous", static_cast<double>(i));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const std::size_t n = in.size(0, kMaxPoints / 2);
  const bool closed = in.flag();
  const std::vector<Point> points = in.points(n, 3);
  PathFrameOptions options;
  options.mode = static_cast<FrameMode>(in.index(3));
  options.forward = static_cast<Axis>(in.index(6));
  options.up = static_cast<Axis>(in.index(6));
  if (in.flag()) {
    const Point w = in.point(3);
    options.world_up = Vec3(w.x, w.y, w.z);
  }
  if (in.flag()) options.bank = in.number();
  if (in.flag()) options.max_bank = in.number();
  if (in.flag()) options.bank_smoothing = in.number();
  if (in.flag()) options.minimal_twist_steps = static_cast<int>(in.size(0, 300)) - 8;
  const bool motion = in.flag();
  trace("catmull_rom points", points, 3);
  trace("closed", closed);
  trace("mode (0 tangent, 1 minimal_twist, 2 frenet)", static_cast<int>(options.mode));
  trace("forward (X -X Y -Y Z -Z)", static_cast<int>(options.forward));
  trace("up", static_cast<int>(options.up));
  trace("world_up", {Point(options.world_up, 0.0)}, 3);
  trace("bank", options.bank);
  trace("max_bank", options.max_bank);
  trace("bank_smoothing", options.bank_smoothing);
  trace("minimal_twist_steps", options.minimal_twist_steps);
  trace("motion path", motion);
  if (!ordinary_points(points) || !ordinary_values({options.bank, options.max_bank, options.bank_smoothing})) return 0;
  // Bank smoothing is quadratic in the sample count (issue 15 row 7): the windows stay small here.
  if (std::fabs(options.bank_smoothing) > 1e3) return 0;
  try {
    PiecewiseCubic curve = catmull_rom(points, 3, std::nullopt, {std::nullopt, 0.0, closed});
    const double t0 = curve.t_begin(), t1 = curve.t_end();
    std::vector<double> t;
    for (std::size_t i = 0, count = in.size(0, 64); i < count; ++i)
      t.push_back(t0 + (t1 - t0) * (in.byte() / 240.0 - 0.03));
    if (in.byte() % 4 != 0) std::sort(t.begin(), t.end());
    trace("samples", t);
    if (!motion) {
      const std::vector<Quat> q = path_frames(curve, t, options);
      check_orientations(q, t.size());
      const Vec3 forward = axis_vector(options.forward);
      double longest = 0.0;
      for (double ti : t) longest = std::fmax(longest, glm::length(Vec3(curve.evaluate(ti, 1))));
      for (std::size_t i = 0; i < t.size(); ++i) {
        const Vec3 d1(curve.evaluate(t[i], 1));
        if (!(glm::length(d1) > 1e-3 * longest)) continue;  // also every d1 zero (clamped)
        const double along = glm::dot(rotate(q[i], forward), glm::normalize(d1));
        check(along >= 1.0 - 1e-6, "forward axis along the tangent", t[i], along);
      }
    } else {
      const Timing timing = in.flag() ? Timing::constant(0.0, 1.0 + in.byte()) : Timing::ease(0.0, 1.0 + in.byte());
      const MotionPath path(std::move(curve), timing);
      std::vector<double> frames;
      for (double ti : t) frames.push_back(timing.start() + (timing.end() - timing.start()) * (ti - t0) / (t1 - t0));
      check_orientations(path_frames(path, frames, options), frames.size());
      for (auto quantity : {MotionQuantity::Parameter, MotionQuantity::Distance, MotionQuantity::Speed,
                            MotionQuantity::Position, MotionQuantity::Velocity, MotionQuantity::Acceleration}) {
        std::vector<double> out(frames.size() * path.width(quantity));
        path.sample_many(frames.data(), frames.size(), quantity, out.data());
        for (double v : out) check(std::isfinite(v), "finite motion samples", v);
        if (quantity == MotionQuantity::Distance)
          for (double v : out) check(v >= 0.0 && v <= path.length(), "distance in [0, length]", v, path.length());
      }
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
