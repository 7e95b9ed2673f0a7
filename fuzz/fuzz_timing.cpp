// Timing: constant, ease (every shape, any accel_end / decel_start), from_keys and from_speed on
// arbitrary frames and values, then evaluate / evaluate_many at arbitrary frames.
//
// Promised when the factory does not throw: start < end, both finite; fraction(start) = 0 and
// fraction(end) = 1; the fraction lies in [0, 1] at every frame that is not NaN and never
// decreases with the frame; at ordinary inputs the rate and the acceleration are finite, the
// rate >= 0; outside [start, end] the derivatives are 0; evaluate_many agrees with evaluate;
// NaN frames throw.
#include <algorithm>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/timing.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

namespace {

// Fractions for from_keys: mostly a valid non-decreasing run from 0 to 1, sometimes anything.
std::vector<double> fractions(FuzzInput& in, std::size_t count) {
  if (in.byte() % 4 == 0) return in.numbers(count);
  std::vector<double> steps;
  double total = 0.0;
  for (std::size_t i = 1; i < count; ++i)
    steps.push_back(in.byte() % 3 == 0 ? 0.0 : in.byte() + 1.0), total += steps.back();
  std::vector<double> out{0.0};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) sum += steps[i], out.push_back(total > 0 ? sum / total : 0.0);
  if (count >= 2) out.push_back(1.0);
  return out;
}

Timing make(FuzzInput& in, bool& ordinary) {
  const std::size_t kind = in.index(4);
  trace("kind (0 constant, 1 ease, 2 from_keys, 3 from_speed)", kind);
  if (kind <= 1) {
    const double start = in.number(), end = in.number();
    trace("start", start);
    trace("end", end);
    ordinary = ordinary_values({start, end}) && end - start > 1e-6 * std::fmax(std::fabs(start), std::fabs(end));
    if (kind == 0) return Timing::constant(start, end);
    EaseOptions options;
    if (in.flag()) options.accel_end = in.flag() ? in.number() : start + (end - start) * (in.byte() / 255.0);
    if (in.flag()) options.decel_start = in.flag() ? in.number() : start + (end - start) * (in.byte() / 255.0);
    options.shape = static_cast<EaseShape>(in.index(4));
    // Ramps shorter than kMinRampFraction of the span count as none, so every accel_end and
    // decel_start inside the span gives finite accelerations at ordinary spans.
    for (const auto& frame : {options.accel_end, options.decel_start})
      if (frame) ordinary = ordinary && ordinary_values({*frame});
    trace("accel_end", options.accel_end.value_or(NAN));
    trace("decel_start", options.decel_start.value_or(NAN));
    trace("shape", static_cast<int>(options.shape));
    return Timing::ease(start, end, options);
  }
  const std::size_t n = in.size(0, kMaxPoints);
  const std::vector<double> frames = in.times(in.flag() ? n : in.size(0, kMaxPoints));
  trace("frames", frames);
  ordinary = ordinary_values(frames);
  for (std::size_t i = 1; i < frames.size(); ++i)
    ordinary = ordinary && frames[i] - frames[i - 1] > 1e-9 * std::fmax(std::fabs(frames[i]), 1.0);
  if (kind == 2) {
    const std::vector<double> values = fractions(in, n);
    trace("fractions", values);
    return Timing::from_keys(frames, values);
  }
  std::vector<double> speeds = in.numbers(n);
  if (in.flag())
    for (double& v : speeds) v = std::fabs(v);
  trace("speeds", speeds);
  ordinary = ordinary && ordinary_values(speeds);
  return Timing::from_speed(frames, speeds);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  bool ordinary = false;
  std::optional<Timing> timing;
  try {
    timing.emplace(make(in, ordinary));
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const double start = timing->start(), end = timing->end();
  check(std::isfinite(start) && std::isfinite(end) && start < end, "finite start < end", start, end);
  check(timing->fraction(start) == 0.0, "fraction(start) = 0", timing->fraction(start));
  check(timing->fraction(end) == 1.0, "fraction(end) = 1", timing->fraction(end));

  std::vector<double> frames = in.numbers(in.size(0, 24));
  for (double& f : frames)
    if (in.byte() % 4 != 0) f = start + (end - start) * (in.byte() / 240.0 - 0.03);  // mostly inside
  frames.push_back(start);
  frames.push_back(end);
  frames.erase(std::remove_if(frames.begin(), frames.end(), [](double f) { return std::isnan(f); }), frames.end());
  std::sort(frames.begin(), frames.end());
  trace("frames", frames);
  for (int derivative = 0; derivative <= 2; ++derivative) {
    std::vector<double> many(frames.size());
    timing->evaluate_many(frames.data(), frames.size(), derivative, many.data());
    double previous = 0.0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const double value = timing->evaluate(frames[i], derivative);
      check(value == many[i] || (std::isnan(value) && std::isnan(many[i])), "evaluate_many agrees with evaluate",
            many[i], value);
      const bool outside = frames[i] < start || frames[i] > end;
      if (derivative == 0) {
        check(value >= 0.0 && value <= 1.0, "fraction in [0, 1]", frames[i], value);
        check(value >= previous, "fraction non-decreasing", previous, value);
        previous = value;
      } else if (outside) {
        check(value == 0.0, "derivatives zero outside [start, end]", frames[i], value);
      } else if (ordinary) {
        check(std::isfinite(value), "finite rate and acceleration", frames[i], value);
        if (derivative == 1) check(value >= -1e-9 / (end - start), "rate >= 0", frames[i], value);
      }
    }
  }
  bool threw = false;
  try {
    timing->fraction(std::numeric_limits<double>::quiet_NaN());
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  check(threw, "fraction(NaN) throws");
  return 0;
}
