#include "world/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "image_codecs.h"
#include "world/png_encoder.h"

namespace world {

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename into place: " + ec.message());
  }
}

void write_image_atomically(const std::string& path, const cv::Mat& image) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png" || ext == ".PNG") {
    if (std::optional<std::string> png = encode_png(image)) return write_file_atomically(path, *png);
  }
  std::vector<unsigned char> buf;
  const bool ok = !ext.empty() && image_codecs::encode(ext, image, buf);
  if (!ok) throw std::runtime_error(path + ": cannot encode image as '" + ext + "'");
  write_file_atomically(path, std::string(buf.begin(), buf.end()));
}

}  // namespace world
