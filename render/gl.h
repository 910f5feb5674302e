// The one way render/ includes OpenGL. OSMesa's libOSMesa.so exports every gl* entry point,
// so calls go straight to it: no loader, and never libGL/OpenGL::GL next to it, whose glvnd
// stubs would silently swallow every call (tooling.md section 2).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
