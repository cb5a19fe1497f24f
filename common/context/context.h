#pragma once
// A GL 3.3+ core context from one of several back-ends, chosen at run time.
//   glfw   : a window (needs DISPLAY or WAYLAND_DISPLAY)
//   egl    : EGL on Mesa's surfaceless platform, or the EGL device platform when a
//            hardware device exists (SANDBOX_EGL_PLATFORM=auto|device|surfaceless)
//   osmesa : libOSMesa, loaded with dlopen at run time (Mesa 25.1 removed it)
// Headless back-ends have no default framebuffer worth drawing to: the App draws into a
// framework-owned FBO that stands in for the screen.
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sandbox {

enum class Backend { Auto, Glfw, Egl, OSMesa };

// The GL version every back-end asks for: the labs' shaders are #version 330 core.
constexpr int kGLMajor = 3, kGLMinor = 3;

// "auto", "glfw", "egl", "osmesa" -> Backend; throws UsageError naming the value otherwise.
Backend parseBackend(const std::string& name);
std::string backendName(Backend b);
// Auto resolves to Glfw when a window is wanted and a display is set, else to the first
// headless back-end that starts: egl, then osmesa.
bool displayAvailable();

struct ContextOptions {
    Backend backend = Backend::Auto;
    int width = 512;
    int height = 512;
    std::string title = "GL Shading Sandbox";
    // A window is wanted. With Backend::Auto, false picks a headless back-end even when a
    // display exists; with Backend::Glfw, false opens a hidden window.
    bool visible = true;
};

// Input events a window reports; headless contexts never call them.
struct WindowCallbacks {
    std::function<void(int key)> onKey;                  // GLFW key code
    std::function<void(double dx, double dy, bool left)> onDrag;  // pixels
    std::function<void(double dy)> onScroll;
    std::function<void(int w, int h)> onResize;          // framebuffer pixels
};

class Context {
public:
    virtual ~Context() = default;
    virtual Backend backend() const = 0;
    // A short description of the back-end variant, e.g. "egl (surfaceless)".
    virtual std::string description() const = 0;
    virtual bool headless() const = 0;
    // Window: poll events and report whether the user asked to close. Headless: false.
    virtual bool shouldClose() { return false; }
    virtual void pollEvents() {}
    virtual void swapBuffers() {}
    virtual void setCallbacks(const WindowCallbacks&) {}
    virtual void requestClose() {}
    // The back-end's window (a GLFWwindow* for glfw), for a UI toolkit; nullptr headless.
    virtual void* nativeWindow() const { return nullptr; }
    // Size of the default framebuffer in pixels (window) or the requested size (headless).
    virtual void framebufferSize(int& w, int& h) const = 0;
};

// Creates the context, makes it current and loads GL through glad.
// Throws ContextError naming the back-end, the reason and the other back-ends.
std::unique_ptr<Context> createContext(const ContextOptions& options);

// No headless back-end can start here: this build has no EGL and libOSMesa cannot be opened.
// Auto then renders "headless" in a hidden window, which needs the display.
bool headlessNeedsDisplay();

// Back-end constructors (one file each); used by createContext.
std::unique_ptr<Context> createGlfwContext(const ContextOptions& options);
std::unique_ptr<Context> createEglContext(const ContextOptions& options);
std::unique_ptr<Context> createOSMesaContext(const ContextOptions& options);
bool eglBuiltIn();         // false in a build without EGL (context_egl_none.cpp)
bool osmesaLoadable();     // libOSMesa opens (context_osmesa.cpp)

struct GLInfo {
    std::string version, renderer, vendor, glsl;
    int maxRenderbufferSize = 0;
    int maxTextureSize = 0;
};
GLInfo queryGLInfo();

}  // namespace sandbox
