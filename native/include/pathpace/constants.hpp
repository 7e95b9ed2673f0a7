// Mathematical constants shared by the native code (one definition each).
#pragma once

namespace pathpace {

// pi to double precision (std::numbers::pi is C++20; PathPace is C++17).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace pathpace
