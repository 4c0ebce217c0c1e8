#include "vislab/util/format.h"

#include <cstdio>

namespace vislab::util {

std::string formatNumber(double x, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace vislab::util
