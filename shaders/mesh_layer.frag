#version 330 core
// One layer of the depth peeling: the nearest surface beyond the previous layer's by more than `separation`, its
// distance along the pixel's ray and its lit, premultiplied colour (render::SceneMeshes::trace and shadeMeshHit on
// the CPU). The ray caster (raycast.frag, MESH_LAYERS) composites the layers with the volume.
#include "lib/enums.glsl"
#include "lib/view_camera.glsl"
#include "lib/shading.glsl"

in vec3 worldPos;
in vec3 worldNormal;
layout(location = 0) out vec4 layerColor;
layout(location = 1) out float layerDepth;

uniform int peelLayer;         // 0: the nearest surface
uniform sampler2D previousDepth;  // the layer before (peelLayer > 0)
uniform float separation;      // world units (render::SceneMeshes::separation)
uniform vec3 meshColor;
uniform float meshOpacity;
uniform int shading;           // render::Shading: none lights a mesh with Phong
uniform vec4 material;
uniform int lightAtEye;
uniform vec3 lightDirection;
uniform vec4 gooch;
uniform float goochEdge;

void main() {
  vec3 eye = cameraEye();
  vec3 d = camOrtho == 1 ? camForward : normalize(worldPos - eye);
  float t = camOrtho == 1 ? dot(worldPos - eye, camForward) : length(worldPos - eye);
  vec2 clipT = clipRange(d);
  if (t < clipT.x || t > clipT.y) discard;
  if (peelLayer > 0 && t <= texelFetch(previousDepth, ivec2(gl_FragCoord.xy), 0).r + separation) discard;
  vec3 view = -d, n = normalize(worldNormal);
  if (!(length(worldNormal) > 1e-12)) n = normalize(cross(dFdx(worldPos), dFdy(worldPos)));
  n = faceViewer(n, view);
  vec3 l = lightAtEye == 1 ? view : normalize(-lightDirection);
  vec3 c = shading == SHADING_GOOCH         ? goochColor(meshColor, n, l, view, gooch, goochEdge)
         : shading == SHADING_BLINN_PHONG ? litColor(meshColor, blinnPhongTerms(n, l, view, material))
                                          : litColor(meshColor, phongTerms(n, l, view, material));
  float a = clamp(meshOpacity, 0.0, 1.0);
  layerColor = vec4(c * a, a);
  layerDepth = t;
}
