// libOSMesa and the GL entry points the renderer calls, loaded on first use.
//
// mvcs links no GL library: loading libOSMesa pulls in LLVM (llvmpipe), about 40 ms and
// tens of megabytes, which every command would pay at start-up although only the ones
// that draw need it. osmesa() dlopens kOsMesaLibrary the first time a picture is drawn
// and resolves OSMesaCreateContextExt, OSMesaMakeCurrent, OSMesaDestroyContext and
// OSMesaGetProcAddress with dlsym, and every GL function below through
// OSMesaGetProcAddress. The library stays loaded until the process exits.
//
// Errors: RenderUnavailable (a RenderError) when the library cannot be loaded ("cannot
// draw: libOSMesa.so.8 not found (install libosmesa6)") or lacks an entry point; a
// failed load is retried on the next call. Thread-safe: the first call loads, racing
// callers wait for it; the table is immutable afterwards.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "core/render/Renderer.h"

namespace mvcs::core::render {

// The soname Debian's libosmesa6 ships.
inline constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";
inline constexpr const char* kOsMesaPackage = "libosmesa6";

#define MVCS_OSMESA_FUNCTIONS(X) \
  X(OSMesaCreateContextExt)      \
  X(OSMesaMakeCurrent)           \
  X(OSMesaDestroyContext)        \
  X(OSMesaGetProcAddress)

#define MVCS_GL_FUNCTIONS(X)                                                                                    \
  X(glBlendFunc) X(glClear) X(glClearColor) X(glClearDepth) X(glColor4ub) X(glColorMask) X(glColorPointer)    \
  X(glDepthFunc) X(glDepthMask) X(glDisable) X(glDisableClientState) X(glDrawArrays) X(glEnable)              \
  X(glEnableClientState) X(glFinish) X(glLineWidth) X(glLoadIdentity) X(glMatrixMode) X(glOrtho)              \
  X(glPolygonOffset) X(glScaled) X(glShadeModel) X(glTranslated) X(glVertexPointer) X(glViewport)

// One member per function, named and typed as the function (gl.glViewport(...)).
struct OsMesaLibrary {
#define MVCS_DECLARE_ENTRY(name) decltype(&::name) name = nullptr;
  MVCS_OSMESA_FUNCTIONS(MVCS_DECLARE_ENTRY)
  MVCS_GL_FUNCTIONS(MVCS_DECLARE_ENTRY)
#undef MVCS_DECLARE_ENTRY
};

// The process's table, loaded from kOsMesaLibrary on the first call.
const OsMesaLibrary& osmesa();

// Loads `soname` (dlopen's search: LD_LIBRARY_PATH, then the system's) and resolves the
// table; `package` names what to install when it is missing. For osmesa() and its tests.
OsMesaLibrary load_osmesa(const char* soname, const char* package);

}  // namespace mvcs::core::render
