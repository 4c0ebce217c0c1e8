#pragma once
// A value for a settings-table row that differs from the current one and lies inside the row's range, for
// the tests that walk every row (tests/model/test_fields.cpp, tests/app/test_bin_fields.cpp).
#include <algorithm>

#include "vislab/util/fields.h"

namespace vislab::test {

template <typename S>
fields::Value otherValue(const fields::Field<S>& f, const S& s) {
  fields::Value v = f.get(s);
  using fields::Kind;
  for (int i = 0; i < v.n; ++i) {
    double& x = v.v[i];
    if (f.kind == Kind::Bool)
      x = 1.0 - x;
    else if (f.kind == Kind::Enum)
      x = static_cast<double>((static_cast<int>(x) + 1) % f.names->count());
    else if (f.kind == Kind::Int)
      x = x + 1 <= f.max ? x + 1 : x - 1;
    else {
      // A float value at about a third of the range (of [-100, 100] for unbounded rows), representable as float.
      const double lo = std::max(f.min, -100.0), hi = std::min(f.max, 100.0);
      double y = static_cast<float>(lo + (0.37 + 0.05 * i) * (hi - lo));
      if (y == x) y = static_cast<float>(lo + 0.61 * (hi - lo));
      x = y;
    }
  }
  return v;
}

}  // namespace vislab::test
