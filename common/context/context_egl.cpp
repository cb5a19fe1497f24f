// EGL back-end without any window system.
//   surfaceless: Mesa's EGL_MESA_platform_surfaceless (llvmpipe on a CPU-only machine)
//   device:      EGL_EXT_platform_device on a hardware device (e.g. NVIDIA's driver)
// SANDBOX_EGL_PLATFORM=auto|device|surfaceless chooses; auto takes a hardware device when
// one exists and surfaceless otherwise.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "context/context.h"
#include "context/gl_loader.h"
#include "core/error.h"

namespace sandbox {
namespace {

constexpr int kMaxDevices = 16;
const char* kEglAlternatives = "try --gl osmesa, or --gl glfw with a display";

std::string eglErrorName(EGLint e) {
    switch (e) {
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        default: return "EGL error " + std::to_string(e);
    }
}

[[noreturn]] void fail(const std::string& what) {
    throw ContextError("egl: " + what + " (" + eglErrorName(eglGetError()) + "); " + kEglAlternatives);
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

GLADapiproc eglGetProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}

struct PlatformDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string description;
};

// A device whose extensions do not include EGL_MESA_device_software, if any.
PlatformDisplay hardwareDeviceDisplay(PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay) {
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!queryDevices || !queryDeviceString) return {};
    EGLDeviceEXT devices[kMaxDevices];
    EGLint count = 0;
    if (!queryDevices(kMaxDevices, devices, &count)) return {};
    for (EGLint i = 0; i < count; ++i) {
        const char* extensions = queryDeviceString(devices[i], EGL_EXTENSIONS);
        if (hasExtension(extensions, "EGL_MESA_device_software")) continue;
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY) return {d, "egl (device " + std::to_string(i) + ")"};
    }
    return {};
}

PlatformDisplay openDisplay() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) fail("eglGetPlatformDisplayEXT is missing (is libegl-mesa0 installed?)");

    const char* env = std::getenv("SANDBOX_EGL_PLATFORM");
    const std::string platform = env && *env ? env : "auto";
    if (platform != "auto" && platform != "device" && platform != "surfaceless")
        throw UsageError("SANDBOX_EGL_PLATFORM=" + platform + ": unknown (use auto, device or surfaceless)");

    if (platform != "surfaceless" && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        PlatformDisplay device = hardwareDeviceDisplay(getPlatformDisplay);
        if (device.display != EGL_NO_DISPLAY) return device;
    }
    if (platform == "device")
        throw ContextError("egl: SANDBOX_EGL_PLATFORM=device but no hardware EGL device was found; " +
                           std::string(kEglAlternatives));
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        throw ContextError("egl: EGL_MESA_platform_surfaceless is not available (is libegl-mesa0 installed?); " +
                           std::string(kEglAlternatives));
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) fail("cannot open the surfaceless display");
    return {d, "egl (surfaceless)"};
}

class EglContextImpl : public Context {
public:
    explicit EglContextImpl(const ContextOptions& options) : width_(options.width), height_(options.height) {
        PlatformDisplay pd = openDisplay();
        display_ = pd.display;
        description_ = pd.description;
        if (!eglInitialize(display_, nullptr, nullptr)) fail("eglInitialize failed");
        if (!eglBindAPI(EGL_OPENGL_API)) fail("desktop OpenGL is not available through EGL");
        // The default EGL_SURFACE_TYPE is EGL_WINDOW_BIT, which no headless config has.
        const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config;
        EGLint numConfigs = 0;
        if (!eglChooseConfig(display_, configAttribs, &config, 1, &numConfigs) || numConfigs == 0)
            fail("no EGL config supports desktop OpenGL");
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, kGLMajor,
                                         EGL_CONTEXT_MINOR_VERSION, kGLMinor,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
        if (context_ == EGL_NO_CONTEXT) fail("cannot create a GL 3.3 core context");
        // No surface at all: the App renders into its own FBO (EGL_KHR_surfaceless_context).
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            fail("cannot make the context current without a surface");
        loadGLFunctions(eglGetProc, "egl");
    }
    ~EglContextImpl() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    Backend backend() const override { return Backend::Egl; }
    std::string description() const override { return description_; }
    bool headless() const override { return true; }
    void framebufferSize(int& w, int& h) const override { w = width_; h = height_; }

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string description_;
    int width_, height_;
};

}  // namespace

bool eglBuiltIn() { return true; }

std::unique_ptr<Context> createEglContext(const ContextOptions& options) {
    return std::make_unique<EglContextImpl>(options);
}

}  // namespace sandbox
