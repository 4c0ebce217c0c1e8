#include "vislab/anim/keyframes.h"

#include <algorithm>
#include <array>

namespace vislab::anim {

const fields::EnumNames& interpNames() {
  static constexpr std::array<const char*, 3> kNames = {"step", "linear", "smooth"};
  static const fields::EnumNames names{kNames, {}};
  return names;
}
const fields::EnumNames& easeNames() {
  static constexpr std::array<const char*, 4> kNames = {"none", "in", "out", "in-out"};
  static const fields::EnumNames names{kNames, {}};
  return names;
}

double ease(Ease e, double u) {
  switch (e) {
    case Ease::In:
      return u * u;
    case Ease::Out:
      return 1.0 - (1.0 - u) * (1.0 - u);
    case Ease::InOut:
      return u * u * (3.0 - 2.0 * u);
    default:
      return u;
  }
}

Segment segmentAt(std::span<const double> times, double t) {
  const int n = static_cast<int>(times.size());
  if (n == 0 || t <= times[0]) return {0, 0.0};
  if (t >= times[n - 1]) return {n - 1, 0.0};
  const int k = static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double h = times[k + 1] - times[k];
  return {k, h > 0.0 ? (t - times[k]) / h : 0.0};
}

namespace {
// The tangent at key k of one component c (Catmull-Rom for uneven times, one-sided at the ends).
double tangent(std::span<const double> times, std::span<const std::vector<double>> values, int k, size_t c) {
  const int n = static_cast<int>(times.size());
  const int a = std::max(k - 1, 0), b = std::min(k + 1, n - 1);
  const double dt = times[b] - times[a];
  return dt > 0.0 ? (values[b][c] - values[a][c]) / dt : 0.0;
}
}  // namespace

std::vector<double> interpolate(std::span<const double> times, std::span<const std::vector<double>> values,
                                Interp interp, Ease e, double t) {
  const Segment s = segmentAt(times, t);
  const int k = s.index;
  if (interp == Interp::Step || s.u == 0.0 || k + 1 >= static_cast<int>(times.size())) return values[k];
  const double u = ease(e, s.u), h = times[k + 1] - times[k];
  const std::vector<double>&p0 = values[k], &p1 = values[k + 1];
  std::vector<double> out(p0.size());
  // Cubic Hermite basis (h00, h10, h01, h11) at u.
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  for (size_t c = 0; c < out.size(); ++c) {
    if (interp == Interp::Linear)
      out[c] = p0[c] + u * (p1[c] - p0[c]);
    else
      out[c] = h00 * p0[c] + h10 * h * tangent(times, values, k, c) + h01 * p1[c] +
               h11 * h * tangent(times, values, k + 1, c);
  }
  return out;
}

}  // namespace vislab::anim
