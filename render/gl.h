// The one place that includes OpenGL (internal to render/): core entry points come straight
// from libOSMesa, so no loader is needed; never link libGL next to it.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
// glext.h needs the GL types that osmesa.h (through gl.h) defines first: keep this order.
// clang-format off
#include <GL/osmesa.h>
#include <GL/glext.h>
// clang-format on
