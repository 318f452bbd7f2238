#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/plugins/plugin_api_p.h"

namespace refsplat::detail {

namespace {

// Where a plugin may be: REFSPLAT_PLUGIN_DIR; beside the running program
// and up to two directories above it (a build tree: build/, build/tests/,
// build/tests/fuzz/), its ../lib/refsplat (an install); beside the shared
// library or Python module this code is in, its refsplat/ (lib/refsplat of
// an installed librefsplat.so) and its parent (a build tree's build/python/);
// the install's plugin directory (a program linking the static library);
// then the loader's own search.
std::vector<std::string> candidates(const std::string& file) {
  std::vector<std::string> out;
  if (const char* d = std::getenv("REFSPLAT_PLUGIN_DIR"); d != nullptr && d[0] != '\0')
    out.push_back((std::filesystem::path(d) / file).string());
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path dir = exe.parent_path();
    out.push_back((dir.parent_path() / "lib" / "refsplat" / file).string());
    for (int up = 0; up < 3 && !dir.empty(); ++up, dir = dir.parent_path()) out.push_back((dir / file).string());
  }
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&candidates), &self) != 0 && self.dli_fname != nullptr) {
    const std::filesystem::path dir = std::filesystem::path(self.dli_fname).parent_path();
    if (dir != exe.parent_path()) {
      out.push_back((dir / "refsplat" / file).string());
      out.push_back((dir / file).string());
      out.push_back((dir.parent_path() / file).string());
    }
  }
#ifdef REFSPLAT_INSTALL_PLUGIN_DIR
  out.push_back((std::filesystem::path(REFSPLAT_INSTALL_PLUGIN_DIR) / file).string());
#endif
  out.push_back(file);
  return out;
}

template <class Api>
const Api& load(const char* file, const char* symbol) {
  std::string tried;
  for (const std::string& path : candidates(file)) {
    if (path.find('/') != std::string::npos && !std::filesystem::exists(path)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      if (path.find('/') != std::string::npos)
        throw std::runtime_error(std::string("cannot load ") + path + ": " + dlerror());
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    auto get = reinterpret_cast<const Api* (*)()>(dlsym(handle, symbol));
    if (get == nullptr) throw std::runtime_error(std::string("cannot load ") + path + ": no " + symbol);
    const Api* api = get();
    if (api == nullptr || api->version != kPluginApiVersion)
      throw std::runtime_error(std::string("cannot load ") + path + ": it is from another build of refsplat");
    return *api;  // never unloaded
  }
  throw std::runtime_error(std::string("cannot find ") + file + " (looked at " + tried +
                           "; REFSPLAT_PLUGIN_DIR names its directory)");
}

}  // namespace

const ImagePluginApi& image_plugin() {
  static const ImagePluginApi& api = load<ImagePluginApi>("librefsplat_images.so", "refsplat_image_plugin");
  return api;
}

const NetcdfPluginApi& netcdf_plugin() {
  static const NetcdfPluginApi& api = load<NetcdfPluginApi>("librefsplat_netcdf.so", "refsplat_netcdf_plugin");
  return api;
}

}  // namespace refsplat::detail
