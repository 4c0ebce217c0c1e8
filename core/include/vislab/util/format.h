#pragma once
// Numbers as text for the files and scripts the project writes (printf's %g: shortest of fixed or exponent).
#include <string>

namespace vislab::util {

// x with `digits` significant digits, as %.<digits>g.
std::string formatNumber(double x, int digits = 6);

}  // namespace vislab::util
