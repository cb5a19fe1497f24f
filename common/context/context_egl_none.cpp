// The EGL back-end of a build without EGL (no libegl-dev when it was configured): --gl egl
// says so, and Auto goes on to the other back-ends (context.cpp).
#include "context/context.h"
#include "core/error.h"

namespace sandbox {

bool eglBuiltIn() { return false; }

std::unique_ptr<Context> createEglContext(const ContextOptions&) {
    throw ContextError("egl: this build has no EGL (it was configured without libegl-dev: install it and "
                       "configure again); try --gl osmesa, or --gl glfw with a display");
}

}  // namespace sandbox
