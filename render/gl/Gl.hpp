#pragma once
/// OpenGL 3.3 core entry points, as libOSMesa exports them (no libGL, no loader).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
