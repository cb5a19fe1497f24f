// The "no framework" baseline of lab 00: the same context, the same three shader files, the
// same card mesh, FBO, uniforms, frames and PNGs as labs/00_hello, written as plain GL.
//   bare_hello --gl egl|osmesa --size WxH --frames N --out-dir DIR
// With SANDBOX_TIMINGS=1 it prints the lab's timing lines on stderr, measured the same way.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stb/stb_image_write.h>  // implementation in Debian's libstb.so

#include "context/osmesa_api.h"  // OSMesa's few types and constants: no OSMesa header needed

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

// ---- the scene of labs/00_hello/scene.h --------------------------------------------------
struct Card {
    glm::vec3 centre;
    glm::vec2 halfSize;
    glm::vec3 colour;
};
const Card kCards[] = {
    {{-0.35f, 0.25f, 0.6f}, {0.55f, 0.45f}, {0.90f, 0.20f, 0.15f}},
    {{0.00f, 0.00f, 0.0f}, {0.55f, 0.45f}, {0.20f, 0.75f, 0.25f}},
    {{0.35f, -0.25f, -0.6f}, {0.55f, 0.45f}, {0.15f, 0.35f, 0.90f}},
};
const glm::vec3 kEye{0.0f, 0.0f, 3.5f}, kTarget{0.0f};
constexpr float kFovYDegrees = 45.0f, kNear = 2.0f, kFar = 5.0f;
const glm::vec3 kClearColour{0.08f, 0.08f, 0.10f}, kDepthClearColour{1.0f};

// ---- contexts, made as common/context/context_egl.cpp and context_osmesa.cpp do ----------
// Kept to destroy the context on the way out, as the framework does.
EGLDisplay gDisplay = EGL_NO_DISPLAY;
EGLContext gEglContext = EGL_NO_CONTEXT;
osmesa::Context gOSMesaContext = nullptr;
osmesa::DestroyContextFn gOSMesaDestroyContext = nullptr;

void destroyContext() {
    if (gEglContext != EGL_NO_CONTEXT) {
        eglMakeCurrent(gDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(gDisplay, gEglContext);
        eglTerminate(gDisplay);
    }
    if (gOSMesaContext) gOSMesaDestroyContext(gOSMesaContext);
}

void createEgl() {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) fail("egl: eglGetPlatformDisplayEXT is missing");
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
        fail("egl: cannot open the surfaceless display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("egl: desktop OpenGL is not available");
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) fail("egl: no config");
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) fail("egl: cannot create a GL 3.3 core context");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("egl: eglMakeCurrent failed");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) fail("egl: glad could not load GL 3.3");
    gDisplay = display;
    gEglContext = context;
}

osmesa::GetProcAddressFn gOSMesaGetProcAddress = nullptr;
GLADapiproc osmesaGetProc(const char* name) { return reinterpret_cast<GLADapiproc>(gOSMesaGetProcAddress(name)); }

void createOSMesa() {
    void* library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library) fail("osmesa: cannot dlopen libOSMesa.so.8");
    auto create = reinterpret_cast<osmesa::CreateContextAttribsFn>(dlsym(library, "OSMesaCreateContextAttribs"));
    auto makeCurrent = reinterpret_cast<osmesa::MakeCurrentFn>(dlsym(library, "OSMesaMakeCurrent"));
    gOSMesaGetProcAddress = reinterpret_cast<osmesa::GetProcAddressFn>(dlsym(library, "OSMesaGetProcAddress"));
    gOSMesaDestroyContext = reinterpret_cast<osmesa::DestroyContextFn>(dlsym(library, "OSMesaDestroyContext"));
    if (!create || !makeCurrent || !gOSMesaGetProcAddress || !gOSMesaDestroyContext) fail("osmesa: libOSMesa lacks a function");
    const int attribs[] = {osmesa::kFormat, osmesa::kRgba, osmesa::kDepthBits, 24,
                           osmesa::kProfile, osmesa::kCoreProfile,
                           osmesa::kContextMajorVersion, 3, osmesa::kContextMinorVersion, 3, 0};
    osmesa::Context context = create(attribs, nullptr);
    if (!context) fail("osmesa: cannot create a GL 3.3 core context");
    static unsigned char pixel[4];  // OSMesa needs a buffer; drawing goes to the FBO
    if (!makeCurrent(context, pixel, GL_UNSIGNED_BYTE, 1, 1)) fail("osmesa: OSMesaMakeCurrent failed");
    if (!gladLoadGL(osmesaGetProc)) fail("osmesa: glad could not load GL 3.3");
    gOSMesaContext = context;
}

// ---- shaders -----------------------------------------------------------------------------
std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path + ": cannot open shader file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

GLuint compile(GLenum type, const std::string& path) {
    const std::string text = readFile(path);
    const char* source = text.c_str();
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = "";
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        for (char* c = log; *c; ++c)
            if (*c == '\n') *c = ' ';
        fail(path + ": compile error: " + log);
    }
    return shader;
}

GLuint program(const char* vertexFile, const char* fragmentFile) {
    const std::string dir = BARE_SHADER_DIR "/";
    GLuint vs = compile(GL_VERTEX_SHADER, dir + vertexFile), fs = compile(GL_FRAGMENT_SHADER, dir + fragmentFile);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) fail(std::string("link error: ") + vertexFile + ", " + fragmentFile);
    return p;
}

void parseSize(const std::string& text, int& w, int& h) {
    char x = 0;
    std::istringstream in(text);
    if (!(in >> w >> x >> h) || x != 'x' || w < 1 || h < 1 || !in.eof()) fail("--size " + text + ": expected WxH");
}

int run(int argc, char** argv) {
    const Clock::time_point start = Clock::now();
    std::string gl = "egl", outDir = ".";
    int width = 512, height = 512, frames = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) fail(a + ": unknown option or missing value");
        const std::string v = argv[++i];
        if (a == "--gl") gl = v;
        else if (a == "--size") parseSize(v, width, height);
        else if (a == "--frames") frames = std::atoi(v.c_str());
        else if (a == "--out-dir") outDir = v;
        else fail(a + ": unknown option");
    }
    if (frames < 1) fail("--frames: expected a whole number >= 1");
    const char* timingsEnv = std::getenv("SANDBOX_TIMINGS");
    const bool timings = timingsEnv && std::strcmp(timingsEnv, "1") == 0;

    // Context.
    Clock::time_point t = Clock::now();
    if (gl == "egl") createEgl();
    else if (gl == "osmesa") createOSMesa();
    else fail("--gl " + gl + ": use egl or osmesa");
    const double contextMs = msSince(t);

    // Screen FBO: RGBA8 colour texture + 24-bit depth renderbuffer.
    GLuint fbo, colour, depth;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("the framebuffer is incomplete");

    // Setup: programs and the card, the positions of makePlane(1, 1, 1, 1) (y = 0, facing +y).
    t = Clock::now();
    const GLuint colourProgram = program("scene.vert", "colour.frag");
    const GLuint depthProgram = program("scene.vert", "depth.frag");
    const float positions[] = {-0.5f, 0, 0.5f, 0.5f, 0, 0.5f, -0.5f, 0, -0.5f, 0.5f, 0, -0.5f};
    const GLuint indices[] = {0, 1, 3, 0, 3, 2};
    GLuint vao, vbo, ibo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof positions, positions, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    struct Locations {
        GLint model, view, projection, colour, nearPlane, farPlane;
    };
    auto locations = [](GLuint p) {
        return Locations{glGetUniformLocation(p, "uModel"), glGetUniformLocation(p, "uView"),
                         glGetUniformLocation(p, "uProjection"), glGetUniformLocation(p, "uColour"),
                         glGetUniformLocation(p, "uNear"), glGetUniformLocation(p, "uFar")};
    };
    const Locations colourAt = locations(colourProgram), depthAt = locations(depthProgram);
    glFinish();
    const double setupMs = msSince(t);

    const glm::mat4 view = glm::lookAt(kEye, kTarget, glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(glm::radians(kFovYDegrees), float(width) / float(height), kNear, kFar);
    std::vector<double> frameMs;
    std::vector<unsigned char> pixels(size_t(width) * height * 4), flipped(pixels.size());
    std::filesystem::create_directories(outDir);
    glViewport(0, 0, width, height);
    for (const char* name : {"color", "no_depth", "depth"}) {
        const bool depthView = std::strcmp(name, "depth") == 0;
        const GLuint p = depthView ? depthProgram : colourProgram;
        const Locations& at = depthView ? depthAt : colourAt;
        for (int frame = 0; frame < frames; ++frame) {
            t = Clock::now();
            const glm::vec3 clear = depthView ? kDepthClearColour : kClearColour;
            glClearColor(clear.r, clear.g, clear.b, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            if (std::strcmp(name, "no_depth") == 0) glDisable(GL_DEPTH_TEST);
            else glEnable(GL_DEPTH_TEST);
            glUseProgram(p);
            glUniformMatrix4fv(at.view, 1, GL_FALSE, glm::value_ptr(view));
            glUniformMatrix4fv(at.projection, 1, GL_FALSE, glm::value_ptr(projection));
            if (depthView) {
                glUniform1f(at.nearPlane, kNear);
                glUniform1f(at.farPlane, kFar);
            }
            for (const Card& c : kCards) {
                glm::mat4 model = glm::translate(glm::mat4(1.0f), c.centre);
                model = glm::rotate(model, glm::radians(90.0f), glm::vec3(1, 0, 0));
                model = glm::scale(model, glm::vec3(2.0f * c.halfSize.x, 1.0f, 2.0f * c.halfSize.y));
                glUniformMatrix4fv(at.model, 1, GL_FALSE, glm::value_ptr(model));
                if (!depthView) glUniform3fv(at.colour, 1, glm::value_ptr(c.colour));
                glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
            }
            if (timings) {
                glFinish();
                frameMs.push_back(msSince(t));
            }
        }
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        const size_t row = size_t(width) * 4;
        for (int y = 0; y < height; ++y)
            std::memcpy(&flipped[(height - 1 - y) * row], &pixels[y * row], row);
        const std::string path = outDir + "/" + name + ".png";
        if (!stbi_write_png(path.c_str(), width, height, 4, flipped.data(), int(row))) fail("cannot write " + path);
    }
    if (glGetError() != GL_NO_ERROR) fail("a GL error occurred");

    if (timings) {
        std::sort(frameMs.begin(), frameMs.end());
        const size_t n = frameMs.size();
        const double medianMs = n % 2 ? frameMs[n / 2] : 0.5 * (frameMs[n / 2 - 1] + frameMs[n / 2]);
        std::fprintf(stderr, "timing context_ms %.6g\ntiming setup_ms %.6g\ntiming frame_ms %.6g\ntiming total_ms %.6g\n",
                     contextMs, setupMs, medianMs, msSince(start));
    }
    destroyContext();  // after the timings, as in the framework
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bare_hello: %s\n", e.what());
        return 1;
    }
}
