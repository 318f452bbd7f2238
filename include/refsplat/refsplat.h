// refsplat's public API in one include (docs/api.md): volumes (made or read
// from files), scenes (from JSON or in code), rendering to a framebuffer or
// an image file, DrawLists recorded and replayed, images compared.
//
//   #include <refsplat/refsplat.h>
//   refsplat::Scene s = refsplat::parse_scene(R"({"data": {"size": 32}})");
//   refsplat::SceneRenderer r(s, refsplat::load_scene_volume(s));
//   refsplat::write_image(r.render(0, {}), "out.png");
#pragma once

#include "util/version.h"

#include "raster/drawlist.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "scene/examples.h"
#include "scene/scene.h"
#include "splat/frame.h"
#include "volume/derived.h"
#include "volume/field.h"
#include "volume/grid.h"
#include "volume/procedural.h"
#include "io/drawlist_file.h"
#include "io/image_compare.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "io/volume_file.h"
