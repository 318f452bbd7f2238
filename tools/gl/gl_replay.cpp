#include "gl_replay.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <stdexcept>
#include <string>

namespace refsplat {

namespace {

GLenum gl_factor(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero:
      return GL_ZERO;
    case BlendFactor::One:
      return GL_ONE;
    case BlendFactor::SrcColor:
      return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor:
      return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor:
      return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor:
      return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha:
      return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
      return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha:
      return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha:
      return GL_ONE_MINUS_DST_ALPHA;
    case BlendFactor::SrcAlphaSaturate:
      return GL_SRC_ALPHA_SATURATE;
  }
  return GL_ONE;
}

GLenum gl_func(CompareFunc f) { return GL_NEVER + GLenum(f); }  // NEVER..ALWAYS are consecutive in GL and here

GLenum gl_wrap(TexWrap w) {
  return w == TexWrap::Repeat ? GL_REPEAT : w == TexWrap::Clamp ? GL_CLAMP : 0x812F /* GL_CLAMP_TO_EDGE */;
}

GLenum gl_env(TexEnvMode m) {
  switch (m) {
    case TexEnvMode::Modulate:
      return GL_MODULATE;
    case TexEnvMode::Blend:
      return GL_BLEND;
    case TexEnvMode::Replace:
      return GL_REPLACE;
    case TexEnvMode::Decal:
      return GL_DECAL;
  }
  return GL_MODULATE;
}

void set(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }

}  // namespace

struct GlReplayer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
  int width, height;
  std::vector<GLuint> textures;
};

GlReplayer::GlReplayer(int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  // Mesa's surfaceless platform needs no display server; other drivers take
  // the default display.
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay d = EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (get_platform_display) {
    d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && !eglInitialize(d, &major, &minor)) d = EGL_NO_DISPLAY;
  }
  if (d == EGL_NO_DISPLAY) {
    d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) throw std::runtime_error("no EGL display");
  }
  impl_->display = d;
  const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                          EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  if (!eglChooseConfig(d, attrs, &cfg, 1, &n) || n < 1) throw std::runtime_error("no EGL config with RGBA8 + depth 24");
  const EGLint pb[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  impl_->surface = eglCreatePbufferSurface(d, cfg, pb);
  if (impl_->surface == EGL_NO_SURFACE) throw std::runtime_error("cannot create an EGL pbuffer");
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("no desktop OpenGL through EGL");
  impl_->context = eglCreateContext(d, cfg, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT) throw std::runtime_error("cannot create a GL context");
  if (!eglMakeCurrent(d, impl_->surface, impl_->surface, impl_->context)) throw std::runtime_error("cannot make the GL context current");
}

GlReplayer::~GlReplayer() {
  if (impl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
    if (impl_->surface != EGL_NO_SURFACE) eglDestroySurface(impl_->display, impl_->surface);
    // No eglTerminate: the display is shared by every replayer of the
    // process, and terminating it would pull the rug from under the others.
  }
}

std::string GlReplayer::renderer() const {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", OpenGL " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

std::vector<uint8_t> GlReplayer::replay(const DrawList& dl) {
  const int W = impl_->width, H = impl_->height;
  if (dl.width() != W || dl.height() != H) throw std::invalid_argument("DrawList size differs from the GL context's");
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, 0, -1);  // window z = vertex z
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DITHER);  // dithering would perturb 8-bit results
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glDeleteTextures(GLsizei(impl_->textures.size()), impl_->textures.data());
  impl_->textures.assign(dl.textures().size(), 0);

  PipelineState current;
  auto apply = [&](const PipelineState& s) {
    set(GL_BLEND, s.blend_enable);
    glBlendFunc(gl_factor(s.blend_src), gl_factor(s.blend_dst));
    set(GL_DEPTH_TEST, s.depth_test);
    glDepthFunc(gl_func(s.depth_func));
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    set(GL_ALPHA_TEST, s.alpha_test);
    glAlphaFunc(gl_func(s.alpha_func), s.alpha_ref);
    const bool tex = s.texture_enable && s.texture != kNoTexture;
    set(GL_TEXTURE_2D, tex);
    if (tex) {
      glBindTexture(GL_TEXTURE_2D, impl_->textures[s.texture]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, s.min_filter == TexFilter::Linear ? GL_LINEAR : GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, s.mag_filter == TexFilter::Linear ? GL_LINEAR : GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(gl_wrap(s.wrap_s)));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(gl_wrap(s.wrap_t)));
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, s.border_color.data());
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(gl_env(s.env_mode)));
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, s.env_color.data());
    glLineWidth(s.line_width);
    set(GL_LINE_SMOOTH, s.line_smooth);
    glPointSize(s.point_size);
    glShadeModel(s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
    current = s;
  };
  apply(dl.states()[0]);

  std::vector<float> pos, col, tc;
  for (const Command& c : dl.commands()) {
    switch (c.op) {
      case Op::Clear: {
        const ClearValues& v = dl.clears()[c.index];
        glClearColor(v.color[0], v.color[1], v.color[2], v.color[3]);
        glClearDepth(v.depth);
        glDepthMask(GL_TRUE);  // glClear honours the depth mask
        glClear((v.clear_color ? GL_COLOR_BUFFER_BIT : 0) | (v.clear_depth ? GL_DEPTH_BUFFER_BIT : 0));
        glDepthMask(current.depth_write ? GL_TRUE : GL_FALSE);
        break;
      }
      case Op::SetState:
        apply(dl.states()[c.index]);
        break;
      case Op::UploadTexture: {
        const Texture& t = dl.textures()[c.index];
        GLuint id;
        glGenTextures(1, &id);
        impl_->textures[c.index] = id;
        glBindTexture(GL_TEXTURE_2D, id);
        const GLenum fmt = t.format() == TexFormat::Luminance ? GL_LUMINANCE
                           : t.format() == TexFormat::LuminanceAlpha ? GL_LUMINANCE_ALPHA
                                                                      : GL_RGBA;
        if (t.type() == TexelType::U8)
          glTexImage2D(GL_TEXTURE_2D, 0, GLint(fmt), t.width(), t.height(), 0, fmt, GL_UNSIGNED_BYTE, t.u8_texels().data());
        else
          glTexImage2D(GL_TEXTURE_2D, 0, GLint(fmt), t.width(), t.height(), 0, fmt, GL_FLOAT, t.f32_texels().data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // no mipmaps: complete with level 0
        if (current.texture_enable && current.texture != kNoTexture && current.texture < c.index)
          glBindTexture(GL_TEXTURE_2D, impl_->textures[current.texture]);
        break;
      }
      case Op::Triangles:
      case Op::Quads: {
        pos.clear(), col.clear(), tc.clear();
        for (uint32_t i = 0; i < c.count; ++i) {
          const Vertex& v = dl.vertices()[c.index + i];
          const float w = 1.0f / v.q;
          pos.insert(pos.end(), {v.x * w, v.y * w, v.z * w, w});
          col.insert(col.end(), {v.r, v.g, v.b, v.a});
          tc.insert(tc.end(), {v.s, v.t});
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, pos.data());
        glColorPointer(4, GL_FLOAT, 0, col.data());
        glTexCoordPointer(2, GL_FLOAT, 0, tc.data());
        glDrawArrays(c.op == Op::Triangles ? GL_TRIANGLES : GL_QUADS, 0, GLsizei(c.count));
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        break;
      }
      case Op::Lines:
      case Op::Points: {
        const LineVertex* v = &dl.line_vertices()[c.index];
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, sizeof(LineVertex), &v->x);
        glColorPointer(4, GL_FLOAT, sizeof(LineVertex), &v->r);
        glDrawArrays(c.op == Op::Lines ? GL_LINES : GL_POINTS, 0, GLsizei(c.count));
        break;
      }
    }
  }
  std::vector<uint8_t> out(size_t(W) * H * 4);
  glFinish();
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL reported an error during the replay");
  return out;
}

}  // namespace refsplat
