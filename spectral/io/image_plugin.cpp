#include "image_plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

namespace spectral {
namespace {

constexpr const char* kModule = "libspectral_oiio.so";

std::string programFolder() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

ImagePlugin load() {
  std::string tried;
  void* h = nullptr;
  if (const std::string dir = programFolder(); !dir.empty()) {
    const std::string path = dir + "/" + kModule;
    h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) tried = dlerror();
  }
  if (!h) {
    h = dlopen(kModule, RTLD_NOW | RTLD_LOCAL);
    if (!h) tried += std::string(tried.empty() ? "" : "; ") + dlerror();
  }
  if (!h)
    throw std::runtime_error(fmt::format("cannot load the image module {} (it is built next to the program): {}", kModule, tried));
  ImagePlugin p;
  p.write8 = reinterpret_cast<SpectralOiioWrite8>(dlsym(h, SPECTRAL_OIIO_WRITE8));
  p.read = reinterpret_cast<SpectralOiioRead>(dlsym(h, SPECTRAL_OIIO_READ));
  if (!p.write8 || !p.read) throw std::runtime_error(fmt::format("the image module {} lacks its functions", kModule));
  return p;  // the module stays loaded until exit
}

std::atomic<double> loadSeconds{0.0};

}  // namespace

double imagePluginLoadSeconds() { return loadSeconds.load(); }

const ImagePlugin& imagePlugin() {
  static std::once_flag once;
  static ImagePlugin plugin;
  static std::string error;
  std::call_once(once, [] {
    const auto start = std::chrono::steady_clock::now();
    try {
      plugin = load();
    } catch (const std::exception& e) {
      error = e.what();
    }
    loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
  if (!plugin.read) throw std::runtime_error(error);
  return plugin;
}

}  // namespace spectral
