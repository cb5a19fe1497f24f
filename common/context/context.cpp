#include "context/context.h"

#include <cstdlib>

#include "core/error.h"
#include "gl/gl.h"

namespace sandbox {

Backend parseBackend(const std::string& name) {
    if (name == "auto") return Backend::Auto;
    if (name == "glfw") return Backend::Glfw;
    if (name == "egl") return Backend::Egl;
    if (name == "osmesa") return Backend::OSMesa;
    throw UsageError("--gl " + name + ": unknown back-end (use auto, glfw, egl or osmesa)");
}

std::string backendName(Backend b) {
    switch (b) {
        case Backend::Auto: return "auto";
        case Backend::Glfw: return "glfw";
        case Backend::Egl: return "egl";
        case Backend::OSMesa: return "osmesa";
    }
    return "?";
}

namespace {

// What makes a headless context possible, in Debian's package names.
constexpr const char* kInstallHint =
    "Install Mesa's EGL (libegl-mesa0 libgl1-mesa-dri, and libegl-dev to build the egl back-end) or "
    "libosmesa6 (Mesa before 25.1), or run with a display (DISPLAY, e.g. under xvfb-run)";

}  // namespace

bool displayAvailable() {
    for (const char* var : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(var);
        if (value && *value) return true;
    }
    return false;
}

bool headlessNeedsDisplay() { return !eglBuiltIn() && !osmesaLoadable(); }

std::unique_ptr<Context> createContext(const ContextOptions& options) {
    switch (options.backend) {
        case Backend::Glfw: return createGlfwContext(options);
        case Backend::Egl: return createEglContext(options);
        case Backend::OSMesa: return createOSMesaContext(options);
        case Backend::Auto: break;
    }
    if (options.visible && displayAvailable()) return createGlfwContext(options);
    // Headless: EGL first (maintained in Mesa), OSMesa when EGL cannot start, and a hidden
    // window when neither does (a build without EGL on a Mesa without OSMesa) but a display
    // is there.
    std::string tried;
    for (const auto create : {createEglContext, createOSMesaContext}) {
        try {
            return create(options);
        } catch (const ContextError& e) {
            tried += std::string(tried.empty() ? "" : "; ") + e.what();
        }
    }
    if (displayAvailable()) {
        ContextOptions hidden = options;
        hidden.visible = false;
        try {
            return createGlfwContext(hidden);
        } catch (const ContextError& e) {
            tried += std::string("; ") + e.what();
        }
    }
    throw ContextError("no headless GL context: " + tried + ". " + kInstallHint);
}

void loadGLFunctions(GLADloadfunc getProcAddress, const std::string& backend) {
    if (!gladLoadGL(getProcAddress))
        throw ContextError(backend + ": the context was created but glad could not load GL 3.3 core");
}

GLInfo queryGLInfo() {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    GLInfo info;
    info.version = str(GL_VERSION);
    info.renderer = str(GL_RENDERER);
    info.vendor = str(GL_VENDOR);
    info.glsl = str(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.maxRenderbufferSize);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    return info;
}

}  // namespace sandbox
