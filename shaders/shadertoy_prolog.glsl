#version 330 core
// Inserted by the lab before every ShaderToy shader (see app/views/shadertoy_view.cpp); the shader
// itself starts after this prolog, and compile errors are mapped back to its own lines.
uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform int iFrame;
uniform float iFrameRate;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
out vec4 vislabFragColor;
#define iGlobalTime iTime
#define texture2D texture
// What follows goes after the shader's own code, as shadertoy.com appends its main(): a mainImage defined as a
// macro (golfed shaders' "#define mainImage(O, u) ...") is then expanded where main() calls it.
#pragma vislab_epilog
#if defined(VISLAB_CUBEMAP)
// A Cube A pass draws each face of a cube map: rayDir is the direction whose lookup finds this texel (the face's
// matrix comes from core/glsl/cubemap.h), rayOri the cube's centre, as on shadertoy.com.
uniform mat3 vislabCubeFace;
void main() {
  vec4 c = vec4(0.0, 0.0, 0.0, 1.0);
  vec2 sc = 2.0 * gl_FragCoord.xy / iResolution.xy - 1.0;
  mainCubemap(c, gl_FragCoord.xy, vec3(0.0), normalize(vislabCubeFace * vec3(sc, 1.0)));
  vislabFragColor = c;
}
#elif defined(VISLAB_SOUND)
// A sound pass: compiled (its errors reported), and drawn as sample `samp` per texel of a 512-wide block, left
// to right and bottom to top; the lab has no sound output, so nothing plays it.
void main() {
  int samp = int(gl_FragCoord.y) * 512 + int(gl_FragCoord.x);
#ifdef VISLAB_SOUND_SAMPLE
  vislabFragColor = vec4(mainSound(samp, float(samp) / iSampleRate), 0.0, 1.0);
#else
  vislabFragColor = vec4(mainSound(float(samp) / iSampleRate), 0.0, 1.0);
#endif
}
#else
void main() {
  vec4 c = vec4(0.0, 0.0, 0.0, 1.0);
  mainImage(c, gl_FragCoord.xy);
#ifdef VISLAB_KEEP_ALPHA
  vislabFragColor = c;  // a buffer pass: RGBA as the shader wrote it (ShaderToy's buffers keep alpha)
#else
  vislabFragColor = vec4(c.rgb, 1.0);  // the image pass is shown opaque
#endif
}
#endif
