// The Compare panel's numbers: A's and B's pictures read back and measured as `vislab compare` measures files.
#include <string>

#include "shell/lab_shell.h"
#include "shell/view_registry.h"

namespace vislab::app {

namespace {
constexpr double kInterval = 0.5;  // seconds of the lab clock between measurements (a readback and SSIM each)

std::string sizeText(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}
}  // namespace

void updateCompareNumbers(Lab& lab) {
  if (!comparing(lab)) {
    lab.compareNumbers = CompareNumbers{};
    lab.compareNumbersAt = -1.0;
    return;
  }
  if (lab.compareNumbersAt >= 0.0 && lab.model.clock - lab.compareNumbersAt < kInterval) return;
  lab.compareNumbersAt = lab.model.clock;
  const ViewKind kind = lab.state().view;
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const auto a = readPicture(lab.views(Side::A).view(kind).picture(), wa, ha);
  const auto b = readPicture(lab.views(Side::B).view(kind).picture(), wb, hb);
  CompareNumbers n;
  if (wa == 0 || wb == 0) {
    n.note = "waiting for both pictures";
  } else if (wa != wb || ha != hb) {
    n.note = "A is " + sizeText(wa, ha) + ", B " + sizeText(wb, hb) + ": no numbers for pictures of two sizes";
  } else {
    n.valid = true;
    n.width = wa;
    n.height = ha;
    n.d = filters::compareImages({wa, ha, a.data()}, {wb, hb, b.data()});
  }
  lab.compareNumbers = n;
}

}  // namespace vislab::app
