// A headless OpenGL context and the GL 1.x entry points the replayer calls,
// fetched through the context's own GetProcAddress. Two kinds: EGL (the
// surfaceless platform on Mesa, a pbuffer on the default display elsewhere:
// what a GPU's vendor driver offers) and OSMesa (Mesa's off-screen library,
// loaded at run time, for machines where EGL cannot make a context). Going
// through a table rather than linked gl* symbols lets both live in one
// process without one library's symbols standing in for the other's.
#pragma once

#include <GL/gl.h>

#include <memory>
#include <string>

namespace refsplat {

// X(name) for every GL function the replayer uses; the type comes from the
// prototype in GL/gl.h.
#define REFSPLAT_GL_FUNCTIONS(X)                                                                               \
  X(AlphaFunc) X(BindTexture) X(BlendFunc) X(Clear) X(ClearColor) X(ClearDepth) X(ColorPointer)               \
  X(DeleteTextures) X(DepthFunc) X(DepthMask) X(Disable) X(DisableClientState) X(DrawArrays) X(Enable)        \
  X(EnableClientState) X(Finish) X(GenTextures) X(GetError) X(GetString) X(Hint) X(LineWidth) X(LoadIdentity) \
  X(MatrixMode) X(Ortho) X(PixelStorei) X(PointSize) X(ReadPixels) X(ShadeModel) X(TexCoordPointer)           \
  X(TexEnvfv) X(TexEnvi) X(TexImage2D) X(TexParameterfv) X(TexParameteri) X(VertexPointer) X(Viewport)

struct GlFunctions {
#define REFSPLAT_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  REFSPLAT_GL_FUNCTIONS(REFSPLAT_GL_MEMBER)
#undef REFSPLAT_GL_MEMBER
};

enum class GlContextKind {
  Auto,    // EGL, else OSMesa
  Egl,
  OsMesa,
};

// "auto", "egl", "osmesa"; throws std::invalid_argument on anything else.
GlContextKind parse_gl_context_kind(const std::string& s);
const char* to_string(GlContextKind k);

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread.
  virtual void make_current() = 0;
  virtual GlContextKind kind() const = 0;
  const GlFunctions& gl() const { return gl_; }

 protected:
  GlFunctions gl_;
};

// An RGBA8 + depth-24 context of the given size. Throws std::runtime_error
// naming what failed (for Auto: both attempts) when none can be made.
std::unique_ptr<GlContext> make_gl_context(int width, int height, GlContextKind kind = GlContextKind::Auto);

}  // namespace refsplat
