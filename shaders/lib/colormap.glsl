// Value-to-colour mapping, the same rules as vislab::color::mapValue (core/src/color/color_mapping.cpp):
// clamp to [clampMin, clampMax], linear or log position, optional diverging centre, then band
// floor(t N) of the N-colour table in `colormap` (a 1D texture of numColors texels).
uniform sampler1D colormap;
uniform int numColors;          // N, 2..256
uniform float clampMin;         // lower end of the mapped range
uniform float clampMax;         // upper end
uniform int scaling;            // 0 linear, 1 log: log(1 + v - min) / log(1 + max - min)
uniform int distinctOutOfRange; // 1: below/above range get their own colours
uniform vec3 belowColor;
uniform vec3 aboveColor;
uniform vec3 nanColor;
uniform int diverging;          // 1: centerValue maps to the middle of the map
uniform float centerValue;

// COLORMAP_LINEAR (defined by the lab when the scaling is linear and there is no diverging centre) and
// COLORMAP_IN_RANGE_ONLY (no own colours outside the range) leave the other branches out: a software
// rasteriser evaluates both sides of a branch, log() included.
float colormapPosition(float v) {
  if (!(clampMax > clampMin)) return 0.0;
  float c = clamp(v, clampMin, clampMax);
#ifndef COLORMAP_LINEAR
  if (diverging == 1 && centerValue > clampMin && centerValue < clampMax)
    return c < centerValue ? 0.5 * (c - clampMin) / (centerValue - clampMin)
                           : 0.5 + 0.5 * (c - centerValue) / (clampMax - centerValue);
  if (scaling == 1) return log(1.0 + c - clampMin) / log(1.0 + clampMax - clampMin);
#endif
  return (c - clampMin) / (clampMax - clampMin);
}

vec3 mapValue(float v) {
  if (isnan(v)) return nanColor;
#ifndef COLORMAP_IN_RANGE_ONLY
  if (distinctOutOfRange == 1) {
    if (v < clampMin) return belowColor;
    if (v > clampMax) return aboveColor;
  }
#endif
  int band = clamp(int(colormapPosition(v) * float(numColors)), 0, numColors - 1);
  return texelFetch(colormap, band, 0).rgb;
}
