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

bool displayAvailable() {
    for (const char* var : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(var);
        if (value && *value) return true;
    }
    return false;
}

std::unique_ptr<Context> createContext(const ContextOptions& options) {
    switch (options.backend) {
        case Backend::Glfw: return createGlfwContext(options);
        case Backend::Egl: return createEglContext(options);
        case Backend::OSMesa: return createOSMesaContext(options);
        case Backend::Auto: break;
    }
    if (options.visible && displayAvailable()) return createGlfwContext(options);
    // Headless: EGL first (maintained in Mesa), OSMesa when EGL cannot start.
    try {
        return createEglContext(options);
    } catch (const ContextError& eglError) {
        try {
            return createOSMesaContext(options);
        } catch (const ContextError& osmesaError) {
            throw ContextError(std::string("no headless GL context: ") + eglError.what() + "; " +
                               osmesaError.what());
        }
    }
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
