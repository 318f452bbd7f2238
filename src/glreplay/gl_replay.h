// Replaying a DrawList through OpenGL (fixed-function / compatibility
// profile) in a headless context (EGL, or OSMesa as the fallback): the
// GPU-validation path. The same code runs on Mesa (llvmpipe, softpipe:
// GALLIUM_DRIVER) and on a vendor driver.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "glreplay/gl_context.h"
#include "raster/drawlist.h"

namespace refsplat {

class GlReplayer {
 public:
  // Throws std::runtime_error when no GL context can be made.
  GlReplayer(int width, int height, GlContextKind kind = GlContextKind::Auto);
  ~GlReplayer();
  GlReplayer(const GlReplayer&) = delete;
  GlReplayer& operator=(const GlReplayer&) = delete;

  std::string renderer() const;  // GL_RENDERER, GL_VERSION and the context kind
  GlContextKind context_kind() const;
  // Replays dl (its size must equal the context's) and reads back RGBA8,
  // bottom-up rows as GL returns them. glFinish is called before returning.
  std::vector<uint8_t> replay(const DrawList& dl);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace refsplat
