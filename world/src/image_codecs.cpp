#include "image_codecs.h"

#include <dlfcn.h>

#include <cstdint>
#include <stdexcept>

#include "world/image_decoding.h"

namespace world::image_codecs {
namespace {

using EncodeFn = bool (*)(const std::string&, const cv::Mat&, std::vector<unsigned char>&);
using ReadFn = void (*)(const std::string&, cv::Mat&);
using DecodeFn = void (*)(const unsigned char*, std::size_t, cv::Mat&);

struct Module {
  EncodeFn encode = nullptr;
  ReadFn read_grayscale = nullptr;
  DecodeFn decode_color = nullptr;
};

void* open_module() {
  // The build tree's module (DSMCL_IMAGE_CODECS_MODULE, an absolute path, so
  // a copied binary still finds it), else by name on the library path.
  if (void* h = dlopen(DSMCL_IMAGE_CODECS_MODULE, RTLD_NOW | RTLD_LOCAL)) return h;
  const std::string first = dlerror();
  if (void* h = dlopen("libdsmcl_image_codecs.so", RTLD_NOW | RTLD_LOCAL)) return h;
  throw std::runtime_error("cannot load the image codecs: " + first);
}

const Module& module() {
  // A throw leaves the static uninitialised: the next call tries again.
  static const Module m = [] {
    void* h = open_module();
    Module loaded;
    loaded.encode = reinterpret_cast<EncodeFn>(dlsym(h, "dsmcl_image_encode"));
    loaded.read_grayscale = reinterpret_cast<ReadFn>(dlsym(h, "dsmcl_image_read_grayscale"));
    loaded.decode_color = reinterpret_cast<DecodeFn>(dlsym(h, "dsmcl_image_decode_color"));
    if (!loaded.encode || !loaded.read_grayscale || !loaded.decode_color)
      throw std::runtime_error(std::string("the image codecs module lacks a function: ") + DSMCL_IMAGE_CODECS_MODULE);
    return loaded;
  }();
  return m;
}

}  // namespace

void load() { module(); }

bool encode(const std::string& ext, const cv::Mat& image, std::vector<unsigned char>& out) {
  return module().encode(ext, image, out);
}

cv::Mat read_grayscale(const std::string& path) {
  cv::Mat img;
  module().read_grayscale(path, img);
  return img;
}

cv::Mat decode_color(const std::string& bytes) {
  cv::Mat img;
  if (bytes.empty() || bytes.size() > static_cast<std::size_t>(INT32_MAX)) return img;
  module().decode_color(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), img);
  return img;
}

}  // namespace world::image_codecs

namespace world {

cv::Mat decode_color_image(const std::string& bytes) { return image_codecs::decode_color(bytes); }

}  // namespace world
