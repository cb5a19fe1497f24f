#pragma once
// The part of OSMesa's API (Mesa's GL/osmesa.h) that the project uses, declared here: libOSMesa
// is opened with dlopen at run time, never linked, so no OSMesa header is needed to build.
// (Mesa 25 declares its functions with APIENTRY, which is undefined after glad's header; Mesa
// 25.1 removed OSMesa altogether.) The values are OSMesa's ABI, stable since Mesa 11.2, which
// added OSMesaCreateContextAttribs.
namespace osmesa {

using Context = struct osmesa_context*;
using Proc = void (*)();

// Attributes of OSMesaCreateContextAttribs (a zero-terminated list of name, value pairs).
constexpr int kFormat = 0x22;            // OSMESA_FORMAT
constexpr int kRgba = 0x1908;            // OSMESA_RGBA, GL_RGBA
constexpr int kDepthBits = 0x30;         // OSMESA_DEPTH_BITS
constexpr int kProfile = 0x33;           // OSMESA_PROFILE
constexpr int kCoreProfile = 0x34;       // OSMESA_CORE_PROFILE
constexpr int kContextMajorVersion = 0x36;  // OSMESA_CONTEXT_MAJOR_VERSION
constexpr int kContextMinorVersion = 0x37;  // OSMESA_CONTEXT_MINOR_VERSION

// The functions, as dlsym returns them (GLenum, GLsizei and GLboolean spelled out).
using CreateContextAttribsFn = Context (*)(const int* attribList, Context sharelist);
using MakeCurrentFn = unsigned char (*)(Context context, void* buffer, unsigned int type, int width, int height);
using GetProcAddressFn = Proc (*)(const char* name);
using DestroyContextFn = void (*)(Context context);

}  // namespace osmesa
