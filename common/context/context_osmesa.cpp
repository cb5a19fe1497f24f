// OSMesa back-end: libOSMesa is opened with dlopen, never linked, so a machine without it
// (Mesa >= 25.1 removed OSMesa) still runs every other back-end.
#include <dlfcn.h>

#include <cstdlib>
#include <iterator>
#include <vector>

#include "context/context.h"
#include "context/gl_loader.h"
#include "context/osmesa_api.h"
#include "core/error.h"

namespace sandbox {
namespace {

constexpr const char* kLibraryNames[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
constexpr int kDepthBits = 24;

struct OSMesaApi {
    void* library = nullptr;
    osmesa::CreateContextAttribsFn createContextAttribs = nullptr;
    osmesa::MakeCurrentFn makeCurrent = nullptr;
    osmesa::GetProcAddressFn getProcAddress = nullptr;
    osmesa::DestroyContextFn destroyContext = nullptr;
};

// glad wants GLADapiproc(const char*); OSMesa's getter has its own pointer type.
OSMesaApi* gApi = nullptr;
GLADapiproc osmesaGetProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(gApi->getProcAddress(name));
}

const char* kOSMesaAlternatives = "try --gl egl (EGL surfaceless) or --gl glfw with a display";

OSMesaApi& loadApi() {
    static OSMesaApi api;
    if (api.library) return api;
    // SANDBOX_OSMESA_LIBRARY names the library file instead, e.g. an OSMesa built by hand.
    std::vector<std::string> names(std::begin(kLibraryNames), std::end(kLibraryNames));
    if (const char* env = std::getenv("SANDBOX_OSMESA_LIBRARY"); env && *env) names = {env};
    std::string tried;
    for (const std::string& name : names) {
        api.library = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (api.library) break;
        tried += (tried.empty() ? "" : ", ") + name;
    }
    if (!api.library)
        throw ContextError("osmesa: libOSMesa not found (tried " + tried +
                           "; Mesa 25.1 and later no longer ship it); " + kOSMesaAlternatives);
    auto sym = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(api.library, name));
        if (!fn) throw ContextError(std::string("osmesa: libOSMesa lacks ") + name + "; " + kOSMesaAlternatives);
    };
    sym(api.createContextAttribs, "OSMesaCreateContextAttribs");
    sym(api.makeCurrent, "OSMesaMakeCurrent");
    sym(api.getProcAddress, "OSMesaGetProcAddress");
    sym(api.destroyContext, "OSMesaDestroyContext");
    return api;
}

class OSMesaContextImpl : public Context {
public:
    explicit OSMesaContextImpl(const ContextOptions& options)
        : api_(loadApi()), width_(options.width), height_(options.height) {
        const int attribs[] = {osmesa::kFormat, osmesa::kRgba,
                               osmesa::kDepthBits, kDepthBits,
                               osmesa::kProfile, osmesa::kCoreProfile,
                               osmesa::kContextMajorVersion, kGLMajor,
                               osmesa::kContextMinorVersion, kGLMinor,
                               0};
        context_ = api_.createContextAttribs(attribs, nullptr);
        if (!context_)
            throw ContextError("osmesa: cannot create a GL 3.3 core context; " + std::string(kOSMesaAlternatives));
        // OSMesa needs a colour buffer to make the context current. Rendering goes to the
        // App's screen FBO, so one pixel is enough.
        buffer_.resize(4);
        if (!api_.makeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw ContextError("osmesa: OSMesaMakeCurrent failed; " + std::string(kOSMesaAlternatives));
        gApi = &api_;
        loadGLFunctions(osmesaGetProc, "osmesa");
    }
    ~OSMesaContextImpl() override {
        if (context_) api_.destroyContext(context_);
    }
    Backend backend() const override { return Backend::OSMesa; }
    std::string description() const override { return "osmesa (libOSMesa, dlopen)"; }
    bool headless() const override { return true; }
    void framebufferSize(int& w, int& h) const override { w = width_; h = height_; }

private:
    OSMesaApi& api_;
    osmesa::Context context_ = nullptr;
    std::vector<unsigned char> buffer_;
    int width_, height_;
};

}  // namespace

bool osmesaLoadable() {
    try {
        loadApi();
        return true;
    } catch (const ContextError&) {
        return false;
    }
}

std::unique_ptr<Context> createOSMesaContext(const ContextOptions& options) {
    return std::make_unique<OSMesaContextImpl>(options);
}

}  // namespace sandbox
