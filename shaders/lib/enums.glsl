// The core's enums as GLSL constants, generated from render::glslEnumConstants() (modeNames(), shadingNames(),
// interpolationNames()); tests/core/test_march_plan.cpp fails when this file and the core disagree.
#ifndef VISLAB_ENUMS_GLSL
#define VISLAB_ENUMS_GLSL
#define MODE_SLICER 0
#define MODE_MIP 1
#define MODE_AVERAGE 2
#define MODE_ISO 3
#define MODE_COMPOSITE 4
#define MODE_TF2D 5
#define MODE_MIDA 6
#define SHADING_NONE 0
#define SHADING_PHONG 1
#define SHADING_GOOCH 2
#define SHADING_BLINN_PHONG 3
#define INTERPOLATION_NEAREST 0
#define INTERPOLATION_LINEAR 1
#define INTERPOLATION_CUBIC 2
#endif
