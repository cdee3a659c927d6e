#pragma once
/// @file
/// Helpers and constants several sources share (each used to carry its own copy, which a unity
/// build, CMakeLists.txt, would see as a redefinition).

#include <nlohmann/json.hpp>
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace bifurc::internal {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180;

/// Wall-clock seconds since `t0` on the steady clock (stage and solve times).
inline double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Root of `i` in a union-find forest stored as parent indices, halving the path on the way.
inline int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// `v` with `digits` decimals ("%.*f"), for sentences and tables.
inline std::string Fixed(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

/// A finite number as JSON; NaN and infinities as null.
inline nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// A point in metres as a JSON array in millimetres.
inline nlohmann::json PointMmJson(const Eigen::Vector3d& p_m) {
  return {p_m.x() * 1e3, p_m.y() * 1e3, p_m.z() * 1e3};
}

/// `text` with & < > " escaped, for HTML text and HTML or XML attribute values in double quotes.
inline std::string EscapeMarkup(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace bifurc::internal
