#pragma once
// The one place the app includes the OpenGL loader; everything GL goes through here.
#include <glad/gl.h>
