// GLFW back-end: a window with a GL 3.3 core context, and its input events.
#include <GLFW/glfw3.h>

#include "context/context.h"
#include "context/gl_loader.h"
#include "core/error.h"

namespace sandbox {
namespace {

const char* kGlfwAlternatives = "without a display use --gl egl or --gl osmesa";

std::string& lastGlfwError() {
    static std::string message;
    return message;
}

GLADapiproc glfwGetProc(const char* name) { return reinterpret_cast<GLADapiproc>(glfwGetProcAddress(name)); }

class GlfwContextImpl : public Context {
public:
    explicit GlfwContextImpl(const ContextOptions& options) {
        glfwSetErrorCallback([](int, const char* description) { lastGlfwError() = description; });
        if (!glfwInit())
            throw ContextError("glfw: cannot start (" + lastGlfwError() + "); " + kGlfwAlternatives);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGLMajor);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGLMinor);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
        window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
        if (!window_) {
            glfwTerminate();
            throw ContextError("glfw: cannot open a GL 3.3 core window (" + lastGlfwError() + "); " + kGlfwAlternatives);
        }
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
        glfwSetWindowUserPointer(window_, this);
        loadGLFunctions(glfwGetProc, "glfw");
        installCallbacks();
    }
    ~GlfwContextImpl() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    Backend backend() const override { return Backend::Glfw; }
    std::string description() const override { return "glfw (window)"; }
    bool headless() const override { return false; }
    bool shouldClose() override { return glfwWindowShouldClose(window_); }
    void pollEvents() override { glfwPollEvents(); }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    void setCallbacks(const WindowCallbacks& callbacks) override { callbacks_ = callbacks; }
    void requestClose() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
    void framebufferSize(int& w, int& h) const override { glfwGetFramebufferSize(window_, &w, &h); }
    void* nativeWindow() const override { return window_; }

private:
    static GlfwContextImpl& self(GLFWwindow* w) {
        return *static_cast<GlfwContextImpl*>(glfwGetWindowUserPointer(w));
    }
    void installCallbacks() {
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            auto& c = self(w).callbacks_;
            if (action == GLFW_PRESS && c.onKey) c.onKey(key);
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
            GlfwContextImpl& s = self(w);
            const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
            const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
            if ((left || right) && s.callbacks_.onDrag) s.callbacks_.onDrag(x - s.lastX_, y - s.lastY_, left);
            s.lastX_ = x;
            s.lastY_ = y;
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
            if (self(w).callbacks_.onScroll) self(w).callbacks_.onScroll(dy);
        });
        glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int width, int height) {
            if (self(w).callbacks_.onResize) self(w).callbacks_.onResize(width, height);
        });
    }

    GLFWwindow* window_ = nullptr;
    WindowCallbacks callbacks_;
    double lastX_ = 0, lastY_ = 0;
};

}  // namespace

std::unique_ptr<Context> createGlfwContext(const ContextOptions& options) {
    return std::make_unique<GlfwContextImpl>(options);
}

}  // namespace sandbox
