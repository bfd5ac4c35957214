#include "world/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "image_codecs.h"
#include "world/input_error.h"
#include "world/png_encoder.h"

namespace world {

void check_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, "", "expected a file to write, found a folder");
  const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::exists(parent, ec)) throw InputError(path, 0, "", "cannot write: its folder does not exist");
  if (!fs::is_directory(parent, ec)) throw InputError(path, 0, "", "cannot write: " + parent.string() + " is not a folder");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(path, 0, "", std::string("cannot write in its folder: ") + std::strerror(errno));
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      const int error = errno;
      std::remove(tmp.c_str());
      throw InputError(path, 0, "", std::string("write failed: ") + std::strerror(error));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path, 0, "", "cannot rename into place: " + ec.message());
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
