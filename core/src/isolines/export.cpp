#include "vislab/isolines/export.h"

#include <algorithm>
#include <cstdio>

#include "vislab/isolines/polyline.h"
#include "vislab/util/format.h"

namespace vislab::isolines {

namespace {
std::string num(float v) {
  return util::formatNumber(v);
}
}  // namespace

std::string toJson(const std::vector<Level>& levels) {
  std::string s = "{\"isolines\": [";
  for (size_t k = 0; k < levels.size(); ++k) {
    s += k ? ",\n  " : "\n  ";
    s += "{\"value\": " + num(levels[k].value) + ", \"segments\": [";
    const auto& segs = levels[k].segments;
    for (size_t i = 0; i < segs.size(); ++i) {
      const auto& g = segs[i];
      s += i ? ", [" : "[";
      s += num(g.x0) + ", " + num(g.y0) + ", " + num(g.x1) + ", " + num(g.y1) + "]";
    }
    s += "]}";
  }
  s += "\n]}\n";
  return s;
}

std::string toSvg(const std::vector<Level>& levels, int width, int height, const std::vector<std::string>& colors) {
  const float w = static_cast<float>(std::max(1, width - 1)), h = static_cast<float>(std::max(1, height - 1));
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(w) + " " + num(h) + "\" width=\"" +
                  num(w * 8) + "\" height=\"" + num(h * 8) + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (size_t k = 0; k < levels.size(); ++k) {
    const std::string color = k < colors.size() ? colors[k] : "#404040";
    s += "<path data-value=\"" + num(levels[k].value) + "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"" +
         num(std::max(w, h) / 400.0f) + "\" d=\"";
    for (const auto& line : stitch(levels[k].segments)) {
      for (size_t i = 0; i < line.points.size(); ++i)
        s += (i ? "L" : "M") + num(line.points[i].x) + " " + num(h - line.points[i].y);  // SVG y runs down
      if (line.closed) s += "Z";
    }
    s += "\"/>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace vislab::isolines
