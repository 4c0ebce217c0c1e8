#pragma once
// Keyframe tracks: a setting's values at key times and how they are interpolated between them (napari-animation's
// and ParaView's Animation View kinds: step, linear, smooth), each segment with an optional ease.
#include <span>
#include <vector>

#include "vislab/util/fields.h"

namespace vislab::anim {

// Step holds a key's value until the next key; Linear joins the keys by straight segments; Smooth is the cubic
// Hermite spline through the keys with Catmull-Rom tangents for uneven key times, m_k = (p_{k+1} - p_{k-1}) /
// (t_{k+1} - t_{k-1}), one-sided at the ends (Fritsch and Carlson's name for it: the "finite difference" tangents).
enum class Interp { Step, Linear, Smooth };
// The segment's own parameter u in [0, 1] reshaped before interpolating: In u^2, Out 1 - (1 - u)^2, InOut
// 3u^2 - 2u^3 (smoothstep: at rest at both keys).
enum class Ease { None, In, Out, InOut };
const fields::EnumNames& interpNames();  // "step", "linear", "smooth"
const fields::EnumNames& easeNames();    // "none", "in", "out", "in-out"

double ease(Ease e, double u);

// Where t falls among increasing key times: the segment [times[index], times[index + 1]] and u within it (0 at
// its start). Before the first key: index 0, u 0; at or after the last: index n - 1, u 0 (the last key holds).
struct Segment {
  int index = 0;
  double u = 0.0;
};
Segment segmentAt(std::span<const double> times, double t);

// The interpolated value at t of keys (times increasing, each value the same number of components, at least one
// key). Components are interpolated one by one; Step (and a single key) gives a key's value exactly.
std::vector<double> interpolate(std::span<const double> times, std::span<const std::vector<double>> values,
                                Interp interp, Ease e, double t);

}  // namespace vislab::anim
