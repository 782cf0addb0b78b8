// The OpenGL core-profile API. libOSMesa exports the GL entry points itself, so we declare
// prototypes and link only OSMesa (never libGL, whose dispatch would shadow it).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
