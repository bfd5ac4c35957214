#pragma once
// The OSMesa and OpenGL entry points the renderer calls, resolved from
// libOSMesa when the first renderer is made (dlopen), not linked: the
// library and the 21 it brings (LLVM among them) cost every process about
// 0.06 CPU s at start-up, and most processes (laser-only runs, log replays,
// sweeps' plots) render nothing. The symbols come from libOSMesa's own
// handle, so a libGL loaded by someone else cannot take the GL calls
// (DEPENDENCIES.md: libOSMesa exports the whole GL API itself).

// GL_GLEXT_PROTOTYPES before any GL header: the buffer-object entry points
// are declared only then (their types are all this header takes from them).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

namespace cameras {

struct OsmesaApi {
#define DSMCL_OSMESA_FUNCTIONS(X)                                                                                  \
  X(OSMesaCreateContextExt) X(OSMesaDestroyContext) X(OSMesaGetCurrentContext) X(OSMesaMakeCurrent)               \
  X(OSMesaPixelStore) X(glBindBuffer) X(glBufferData) X(glClear) X(glClearColor) X(glColor4ub) X(glColorMaterial) \
  X(glColorPointer) X(glDeleteBuffers) X(glDisable) X(glDisableClientState) X(glDrawArrays) X(glEnable)           \
  X(glEnableClientState) X(glFinish) X(glGenBuffers) X(glGetString) X(glLightModelfv) X(glLightfv)                \
  X(glLoadMatrixd) X(glMatrixMode) X(glNormalPointer) X(glPopMatrix) X(glPushMatrix) X(glRotated) X(glScaled)     \
  X(glShadeModel) X(glTranslated) X(glVertexPointer) X(glViewport)
#define DSMCL_OSMESA_MEMBER(name) decltype(&::name) name = nullptr;
  DSMCL_OSMESA_FUNCTIONS(DSMCL_OSMESA_MEMBER)
#undef DSMCL_OSMESA_MEMBER
};

// Loads libOSMesa on the first call; throws std::runtime_error naming the
// library (or the missing function) when it cannot, and tries again on the
// next call.
const OsmesaApi& osmesa_api();

// Whether this process has libOSMesa loaded (tests: none before a renderer).
bool osmesa_loaded();

}  // namespace cameras
