// libOSMesa is loaded on the first picture: a missing library is a typed error that says
// what to install, and the real one yields every entry point the renderer calls.
#include <gtest/gtest.h>

#include "core/render/OsMesaLibrary.h"

namespace mvcs::core::render {
namespace {

TEST(OsMesaLibrary, MissingLibraryNamesThePackage) {
  try {
    load_osmesa("libOSMesa-absent.so.8", "libosmesa6");
    ADD_FAILURE() << "loaded a library that does not exist";
  } catch (const RenderUnavailable& e) {
    EXPECT_STREQ(e.what(), "cannot draw: libOSMesa-absent.so.8 not found (install libosmesa6)");
  }
}

TEST(OsMesaLibrary, ResolvesEveryEntryPoint) {
  const OsMesaLibrary& gl = osmesa();
#define MVCS_EXPECT_ENTRY(name) EXPECT_NE(gl.name, nullptr) << #name;
  MVCS_OSMESA_FUNCTIONS(MVCS_EXPECT_ENTRY)
  MVCS_GL_FUNCTIONS(MVCS_EXPECT_ENTRY)
#undef MVCS_EXPECT_ENTRY
  EXPECT_EQ(&osmesa(), &gl);  // loaded once
}

}  // namespace
}  // namespace mvcs::core::render
