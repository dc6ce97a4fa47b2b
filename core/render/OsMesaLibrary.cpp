#include "core/render/OsMesaLibrary.h"

#include <dlfcn.h>

#include <mutex>
#include <optional>
#include <string>

namespace mvcs::core::render {

OsMesaLibrary load_osmesa(const char* soname, const char* package) {
  std::string library = soname;
  // RTLD_LOCAL: GL's names stay out of the global namespace, so nothing else mvcs loads
  // can bind to them by accident.
  void* handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    std::string reason = why ? why : "";
    if (reason.find("No such file") != std::string::npos || reason.empty())
      throw RenderUnavailable("cannot draw: " + library + " not found (install " + package + ")");
    throw RenderUnavailable("cannot draw: cannot load " + library + ": " + reason);
  }
  OsMesaLibrary gl;
  auto missing = [&](const char* name) {
    ::dlclose(handle);
    return RenderUnavailable("cannot draw: " + library + " has no " + name);
  };
#define MVCS_RESOLVE_OSMESA(name)                                      \
  gl.name = reinterpret_cast<decltype(gl.name)>(::dlsym(handle, #name)); \
  if (!gl.name) throw missing(#name);
  MVCS_OSMESA_FUNCTIONS(MVCS_RESOLVE_OSMESA)
#undef MVCS_RESOLVE_OSMESA
#define MVCS_RESOLVE_GL(name)                                                 \
  gl.name = reinterpret_cast<decltype(gl.name)>(gl.OSMesaGetProcAddress(#name)); \
  if (!gl.name) throw missing(#name);
  MVCS_GL_FUNCTIONS(MVCS_RESOLVE_GL)
#undef MVCS_RESOLVE_GL
  return gl;
}

const OsMesaLibrary& osmesa() {
  // Not a function-local static initialised by the loader: a failed load must not stick,
  // so that a caller can report it and a later call may try again.
  static std::mutex mutex;
  static std::optional<OsMesaLibrary> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (!loaded) loaded = load_osmesa(kOsMesaLibrary, kOsMesaPackage);
  return *loaded;
}

}  // namespace mvcs::core::render
