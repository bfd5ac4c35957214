#include "osmesa_api.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace cameras {
namespace {

void* open_library() {
  // The soname first (any machine with Debian's libosmesa6), then the file
  // the build found (DSMCL_OSMESA_SONAME / DSMCL_OSMESA_LIBRARY, CMake).
  if (void* h = dlopen(DSMCL_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL)) return h;
  const std::string first = dlerror();
  if (void* h = dlopen(DSMCL_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL)) return h;
  throw std::runtime_error("cannot load OSMesa for the camera renderer (is libosmesa6 installed?): " + first);
}

}  // namespace

const OsmesaApi& osmesa_api() {
  // A throw leaves the static uninitialised: the next call tries again. The
  // library is never closed (Mesa's exit-time clean-up expects it loaded).
  static const OsmesaApi api = [] {
    void* h = open_library();
    OsmesaApi loaded;
#define DSMCL_OSMESA_RESOLVE(name)                                                          \
  loaded.name = reinterpret_cast<decltype(&::name)>(dlsym(h, #name));                      \
  if (!loaded.name) throw std::runtime_error(std::string(DSMCL_OSMESA_SONAME " lacks ") + #name);
    DSMCL_OSMESA_FUNCTIONS(DSMCL_OSMESA_RESOLVE)
#undef DSMCL_OSMESA_RESOLVE
    return loaded;
  }();
  return api;
}

bool osmesa_loaded() {
  // RTLD_NOLOAD: a handle only if it is loaded already (and then one more reference).
  void* h = dlopen(DSMCL_OSMESA_SONAME, RTLD_NOW | RTLD_NOLOAD);
  if (!h) h = dlopen(DSMCL_OSMESA_LIBRARY, RTLD_NOW | RTLD_NOLOAD);
  if (!h) return false;
  dlclose(h);
  return true;
}

}  // namespace cameras
