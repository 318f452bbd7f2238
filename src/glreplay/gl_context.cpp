#include "glreplay/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <stdexcept>
#include <vector>

namespace refsplat {

GlContextKind parse_gl_context_kind(const std::string& s) {
  if (s == "auto") return GlContextKind::Auto;
  if (s == "egl") return GlContextKind::Egl;
  if (s == "osmesa") return GlContextKind::OsMesa;
  throw std::invalid_argument("unknown GL context '" + s + "' (auto, egl or osmesa)");
}

const char* to_string(GlContextKind k) {
  switch (k) {
    case GlContextKind::Auto:
      return "auto";
    case GlContextKind::Egl:
      return "egl";
    case GlContextKind::OsMesa:
      return "osmesa";
  }
  return "?";
}

namespace {

// Fills f through get(name); throws naming the first function missing.
template <class Get>
void load_functions(GlFunctions& f, Get get, const char* who) {
#define REFSPLAT_GL_LOAD(name)                                                             \
  f.name = reinterpret_cast<decltype(f.name)>(get("gl" #name));                            \
  if (!f.name) throw std::runtime_error(std::string(who) + " does not provide gl" #name);
  REFSPLAT_GL_FUNCTIONS(REFSPLAT_GL_LOAD)
#undef REFSPLAT_GL_LOAD
}

class EglContext final : public GlContext {
 public:
  EglContext(int width, int height) {
    // Mesa's surfaceless platform needs no display server; other drivers
    // take the default display.
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay d = EGL_NO_DISPLAY;
    EGLint major = 0, minor = 0;
    if (get_platform_display) {
      d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d != EGL_NO_DISPLAY && !eglInitialize(d, &major, &minor)) d = EGL_NO_DISPLAY;
    }
    if (d == EGL_NO_DISPLAY) {
      d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
      if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) throw std::runtime_error("EGL: no display");
    }
    display_ = d;
    const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE,   8, EGL_GREEN_SIZE,      8,
                            EGL_BLUE_SIZE,    8,               EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE,      24,
                            EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(d, attrs, &cfg, 1, &n) || n < 1) throw std::runtime_error("EGL: no config with RGBA8 + depth 24");
    const EGLint pb[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(d, cfg, pb);
    if (surface_ == EGL_NO_SURFACE) throw std::runtime_error("EGL: cannot create a pbuffer");
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: no desktop OpenGL");
    context_ = eglCreateContext(d, cfg, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create a GL context");
    make_current();
    // EGL_KHR_get_all_proc_addresses gives core functions too; the linked
    // libGL is the fallback for drivers without it.
    load_functions(gl_, [](const char* name) {
      void* p = reinterpret_cast<void*>(eglGetProcAddress(name));
      return p ? p : dlsym(RTLD_DEFAULT, name);
    }, "EGL");
  }

  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    // No eglTerminate: the display is shared by every context of the
    // process, and terminating it would pull the rug from under the others.
  }

  void make_current() override {
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) throw std::runtime_error("EGL: cannot make the context current");
  }
  GlContextKind kind() const override { return GlContextKind::Egl; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// OSMesa's entry points, declared here so that the build needs neither its
// header nor its library: it is loaded when asked for.
struct OsMesaApi {
  using Context = void*;
  Context (*CreateContextExt)(GLenum format, GLint depth, GLint stencil, GLint accum, Context share) = nullptr;
  GLboolean (*MakeCurrent)(Context, void* buffer, GLenum type, GLsizei width, GLsizei height) = nullptr;
  void (*DestroyContext)(Context) = nullptr;
  void* (*GetProcAddress)(const char* name) = nullptr;
};

const OsMesaApi& osmesa_api() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
    // Loaded once and never closed (Mesa does not survive being unloaded);
    // RTLD_LOCAL keeps its gl* symbols from standing in for libGL's.
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib) return a;
    a.CreateContextExt = reinterpret_cast<decltype(a.CreateContextExt)>(dlsym(lib, "OSMesaCreateContextExt"));
    a.MakeCurrent = reinterpret_cast<decltype(a.MakeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.DestroyContext = reinterpret_cast<decltype(a.DestroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
    a.GetProcAddress = reinterpret_cast<decltype(a.GetProcAddress)>(dlsym(lib, "OSMesaGetProcAddress"));
    return a;
  }();
  return api;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height) : width_(width), height_(height), buffer_(size_t(width) * height * 4) {
    const OsMesaApi& api = osmesa_api();
    if (!api.CreateContextExt || !api.MakeCurrent || !api.DestroyContext || !api.GetProcAddress)
      throw std::runtime_error("OSMesa: libOSMesa.so.8 cannot be loaded (Debian package libosmesa6)");
    context_ = api.CreateContextExt(GL_RGBA, 24, 0, 0, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an RGBA + depth 24 context");
    make_current();
    load_functions(gl_, api.GetProcAddress, "OSMesa");
  }

  ~OsMesaContext() override { osmesa_api().DestroyContext(context_); }

  void make_current() override {
    if (!osmesa_api().MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }
  GlContextKind kind() const override { return GlContextKind::OsMesa; }

 private:
  int width_, height_;
  std::vector<uint8_t> buffer_;  // the colour buffer OSMesa renders into
  OsMesaApi::Context context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_gl_context(int width, int height, GlContextKind kind) {
  if (kind == GlContextKind::Egl) return std::make_unique<EglContext>(width, height);
  if (kind == GlContextKind::OsMesa) return std::make_unique<OsMesaContext>(width, height);
  try {
    return std::make_unique<EglContext>(width, height);
  } catch (const std::exception& egl) {
    try {
      return std::make_unique<OsMesaContext>(width, height);
    } catch (const std::exception& osmesa) {
      throw std::runtime_error(std::string("no OpenGL context: ") + egl.what() + "; " + osmesa.what());
    }
  }
}

}  // namespace refsplat
