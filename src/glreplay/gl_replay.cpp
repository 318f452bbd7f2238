#include "glreplay/gl_replay.h"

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

}  // namespace

struct GlReplayer::Impl {
  std::unique_ptr<GlContext> context;
  int width, height;
  std::vector<GLuint> textures;
};

GlReplayer::GlReplayer(int width, int height, GlContextKind kind) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  impl_->context = make_gl_context(width, height, kind);
}

GlReplayer::~GlReplayer() = default;

GlContextKind GlReplayer::context_kind() const { return impl_->context->kind(); }

std::string GlReplayer::renderer() const {
  impl_->context->make_current();
  const GlFunctions& gl = impl_->context->gl();
  return std::string(reinterpret_cast<const char*>(gl.GetString(GL_RENDERER))) + ", OpenGL " +
         reinterpret_cast<const char*>(gl.GetString(GL_VERSION)) + " (" + to_string(context_kind()) + ")";
}

std::vector<uint8_t> GlReplayer::replay(const DrawList& dl) {
  const int W = impl_->width, H = impl_->height;
  if (dl.width() != W || dl.height() != H) throw std::invalid_argument("DrawList size differs from the GL context's");
  impl_->context->make_current();
  const GlFunctions& gl = impl_->context->gl();
  auto set = [&](GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); };
  gl.Viewport(0, 0, W, H);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, W, 0, H, 0, -1);  // window z = vertex z
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Disable(GL_DITHER);  // dithering would perturb 8-bit results
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_LIGHTING);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.Hint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  gl.Hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  gl.DeleteTextures(GLsizei(impl_->textures.size()), impl_->textures.data());
  impl_->textures.assign(dl.textures().size(), 0);

  PipelineState current;
  auto apply = [&](const PipelineState& s) {
    set(GL_BLEND, s.blend_enable);
    gl.BlendFunc(gl_factor(s.blend_src), gl_factor(s.blend_dst));
    set(GL_DEPTH_TEST, s.depth_test);
    gl.DepthFunc(gl_func(s.depth_func));
    gl.DepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    set(GL_ALPHA_TEST, s.alpha_test);
    gl.AlphaFunc(gl_func(s.alpha_func), s.alpha_ref);
    const bool tex = s.texture_enable && s.texture != kNoTexture;
    set(GL_TEXTURE_2D, tex);
    if (tex) {
      gl.BindTexture(GL_TEXTURE_2D, impl_->textures[s.texture]);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, s.min_filter == TexFilter::Linear ? GL_LINEAR : GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, s.mag_filter == TexFilter::Linear ? GL_LINEAR : GL_NEAREST);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(gl_wrap(s.wrap_s)));
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(gl_wrap(s.wrap_t)));
      gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, s.border_color.data());
    }
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(gl_env(s.env_mode)));
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, s.env_color.data());
    gl.LineWidth(s.line_width);
    set(GL_LINE_SMOOTH, s.line_smooth);
    gl.PointSize(s.point_size);
    gl.ShadeModel(s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
    current = s;
  };
  apply(dl.states()[0]);

  std::vector<float> pos, col, tc;
  for (const Command& c : dl.commands()) {
    switch (c.op) {
      case Op::Clear: {
        const ClearValues& v = dl.clears()[c.index];
        gl.ClearColor(v.color[0], v.color[1], v.color[2], v.color[3]);
        gl.ClearDepth(v.depth);
        gl.DepthMask(GL_TRUE);  // glClear honours the depth mask
        gl.Clear((v.clear_color ? GL_COLOR_BUFFER_BIT : 0) | (v.clear_depth ? GL_DEPTH_BUFFER_BIT : 0));
        gl.DepthMask(current.depth_write ? GL_TRUE : GL_FALSE);
        break;
      }
      case Op::SetState:
        apply(dl.states()[c.index]);
        break;
      case Op::UploadTexture: {
        const Texture& t = dl.texture(c.index);
        GLuint id;
        gl.GenTextures(1, &id);
        impl_->textures[c.index] = id;
        gl.BindTexture(GL_TEXTURE_2D, id);
        const GLenum fmt = t.format() == TexFormat::Luminance ? GL_LUMINANCE
                           : t.format() == TexFormat::LuminanceAlpha ? GL_LUMINANCE_ALPHA
                                                                      : GL_RGBA;
        if (t.type() == TexelType::U8)
          gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(fmt), t.width(), t.height(), 0, fmt, GL_UNSIGNED_BYTE, t.u8_texels().data());
        else
          gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(fmt), t.width(), t.height(), 0, fmt, GL_FLOAT, t.f32_texels().data());
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // no mipmaps: complete with level 0
        if (current.texture_enable && current.texture != kNoTexture && current.texture < c.index)
          gl.BindTexture(GL_TEXTURE_2D, impl_->textures[current.texture]);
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
        gl.EnableClientState(GL_VERTEX_ARRAY);
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        gl.VertexPointer(4, GL_FLOAT, 0, pos.data());
        gl.ColorPointer(4, GL_FLOAT, 0, col.data());
        gl.TexCoordPointer(2, GL_FLOAT, 0, tc.data());
        gl.DrawArrays(c.op == Op::Triangles ? GL_TRIANGLES : GL_QUADS, 0, GLsizei(c.count));
        gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
        break;
      }
      case Op::Lines:
      case Op::Points: {
        const LineVertex* v = &dl.line_vertices()[c.index];
        gl.EnableClientState(GL_VERTEX_ARRAY);
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.VertexPointer(3, GL_FLOAT, sizeof(LineVertex), &v->x);
        gl.ColorPointer(4, GL_FLOAT, sizeof(LineVertex), &v->r);
        gl.DrawArrays(c.op == Op::Lines ? GL_LINES : GL_POINTS, 0, GLsizei(c.count));
        break;
      }
    }
  }
  std::vector<uint8_t> out(size_t(W) * H * 4);
  gl.Finish();
  gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  if (gl.GetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL reported an error during the replay");
  return out;
}

}  // namespace refsplat
