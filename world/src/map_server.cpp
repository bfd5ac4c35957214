#include "world/map_server.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "image_codecs.h"
#include "world/atomic_file.h"
#include "world/grid_limits.h"
#include "world/input_error.h"
#include "world/yaml_reader.h"

namespace world {
namespace {

std::string read_image_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(4096, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

struct ImageSize {
  double width = 0, height = 0;
  std::string problem;    // empty: a header we know
  std::string truncated;  // empty: the file holds the pixels its header promises
};

// OpenCV's decoders (libpng's, OpenCV's own) write their complaints to
// stderr, which would make a second line beside ours: captured here instead
// and returned in `complaints` (one line) for the message.
cv::Mat imread_quietly(const std::string& path, std::string& complaints) {
  image_codecs::load();  // a failure to load must not leave stderr captured
  std::fflush(stderr);
  std::FILE* capture = std::tmpfile();
  const int saved = capture ? ::dup(STDERR_FILENO) : -1;
  if (saved >= 0) ::dup2(::fileno(capture), STDERR_FILENO);
  cv::Mat img = image_codecs::read_grayscale(path);
  if (saved >= 0) {
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    std::rewind(capture);
    char buf[512];
    while (std::fgets(buf, sizeof buf, capture)) complaints += buf;
  }
  if (capture) std::fclose(capture);
  for (char& c : complaints)
    if (c == '\n' || c == '\r') c = ' ';
  while (!complaints.empty() && complaints.back() == ' ') complaints.pop_back();
  return img;
}

std::uint32_t big_endian32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}

std::int32_t little_endian32(const std::string& b, std::size_t at) {
  const std::uint32_t u = std::uint32_t(std::uint8_t(b[at])) | (std::uint32_t(std::uint8_t(b[at + 1])) << 8) |
                          (std::uint32_t(std::uint8_t(b[at + 2])) << 16) | (std::uint32_t(std::uint8_t(b[at + 3])) << 24);
  std::int32_t v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// Width and height from a PNM (P1-P6), PNG or BMP header; for binary PGM
// and PPM also that the file holds every pixel the header promises.
ImageSize image_size(const std::string& h, std::uintmax_t file_size) {
  ImageSize s;
  if (h.size() >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6') {
    std::size_t pos = 2;
    std::vector<double> fields;
    const std::size_t wanted = (h[1] == '1' || h[1] == '4') ? 2 : 3;  // bitmaps have no maxval
    while (fields.size() < wanted) {
      while (pos < h.size() && (std::isspace(static_cast<unsigned char>(h[pos])) || h[pos] == '#')) {
        if (h[pos] == '#')
          while (pos < h.size() && h[pos] != '\n') ++pos;
        else
          ++pos;
      }
      const std::size_t start = pos;
      double v = 0;
      while (pos < h.size() && std::isdigit(static_cast<unsigned char>(h[pos])) && pos - start < 12) v = v * 10 + (h[pos++] - '0');
      if (pos == start || (pos < h.size() && !std::isspace(static_cast<unsigned char>(h[pos])))) {
        s.problem = "expected a PNM header 'P" + std::string(1, h[1]) + " width height maxval'";
        return s;
      }
      fields.push_back(v);
    }
    s.width = fields[0];
    s.height = fields[1];
    if (wanted == 3 && (fields[2] < 1 || fields[2] > 65535)) {
      s.problem = "expected a PNM maxval of 1 to 65535";
      return s;
    }
    if (h[1] == '5' || h[1] == '6') {
      const double bytes = s.width * s.height * (h[1] == '6' ? 3 : 1) * (fields[2] > 255 ? 2 : 1);
      if (static_cast<double>(file_size) < static_cast<double>(pos + 1) + bytes)
        s.truncated = "image truncated: its header says " + std::to_string(static_cast<long long>(s.width)) + " x " +
                    std::to_string(static_cast<long long>(s.height)) + " pixels, the file is " +
                    std::to_string(file_size) + " bytes";
    }
    return s;
  }
  if (h.size() >= 24 && h.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && h.compare(12, 4, "IHDR") == 0) {
    s.width = big_endian32(h, 16);
    s.height = big_endian32(h, 20);
    return s;
  }
  if (h.size() >= 26 && h[0] == 'B' && h[1] == 'M') {
    s.width = little_endian32(h, 18);
    s.height = std::abs(static_cast<double>(little_endian32(h, 22)));
    return s;
  }
  s.problem = "expected a PGM (or other PNM), PNG or BMP image";
  return s;
}

}  // namespace

OccupancyGrid load_map_server(const std::string& yaml_path) {
  const YamlNode root = YamlNode::load_file(yaml_path);
  root.expect_map();
  root.allow_only({"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  const YamlNode image_key = root["image"];
  const std::string image_path = root.resolve_path(image_key.as_string());
  const double resolution = positive(root["resolution"]);
  const YamlNode origin_node = root["origin"];
  const std::vector<double> origin = origin_node.as_doubles();
  if (origin.size() != 3) origin_node.fail("expected [x, y, yaw] in metres and radians");
  if (std::abs(origin[2]) > 1e-9) origin_node.fail("expected yaw 0 (rotated maps are not supported)");
  const int negate = root.get_int("negate", 0);
  if (negate != 0 && negate != 1) root["negate"].fail("expected 0 or 1");
  const double occ = root.has("occupied_thresh") ? in_range(root["occupied_thresh"], 0.0, 1.0) : 0.65;
  const double fre = root.has("free_thresh") ? in_range(root["free_thresh"], 0.0, 1.0) : 0.196;
  if (fre > occ) root["free_thresh"].fail("expected free_thresh <= occupied_thresh");
  const std::string mode = root.get_string("mode", "trinary");
  if (mode != "trinary" && mode != "scale" && mode != "raw") root["mode"].fail("expected trinary, scale or raw");

  if (!std::filesystem::exists(image_path))
    image_key.fail("image file not found: " + image_path);
  if (std::filesystem::is_directory(image_path)) image_key.fail("expected an image file, found a folder: " + image_path);
  // The header first: OpenCV would allocate what it claims, and writes its own
  // complaints about bad headers to stderr.
  const std::string header = read_image_header(image_path);
  const ImageSize size = image_size(header, std::filesystem::file_size(image_path));
  if (!size.problem.empty()) image_key.fail(size.problem + ": " + image_path);
  if (auto problem = grid_size_problem(size.width, size.height)) image_key.fail(*problem + " (image " + image_path + ")");
  if (!size.truncated.empty()) image_key.fail(size.truncated + ": " + image_path);
  std::string complaints;
  const cv::Mat img = imread_quietly(image_path, complaints);
  if (img.empty())
    image_key.fail("cannot read image (expected a PGM, PNG or BMP): " + image_path +
                   (complaints.empty() ? "" : " (decoder: " + complaints + ")"));
  if (img.cols != size.width || img.rows != size.height)
    image_key.fail("cannot read image: its header says " + std::to_string(size.width) + " x " +
                   std::to_string(size.height) + " pixels, it holds " + std::to_string(img.cols) + " x " +
                   std::to_string(img.rows) + ": " + image_path);

  OccupancyGrid g(img.cols, img.rows, resolution, {origin[0], origin[1]}, OccupancyGrid::kUnknown);
  for (int r = 0; r < img.rows; ++r) {
    const unsigned char* px = img.ptr<unsigned char>(r);
    const int row = img.rows - 1 - r;  // image top row is the map's highest y
    for (int c = 0; c < img.cols; ++c) {
      std::int8_t v;
      if (mode == "raw") {
        v = px[c] > 100 ? OccupancyGrid::kUnknown : (px[c] >= 50 ? OccupancyGrid::kOccupied : OccupancyGrid::kFree);
      } else {
        const double p = negate ? px[c] / 255.0 : (255.0 - px[c]) / 255.0;
        v = p > occ ? OccupancyGrid::kOccupied : (p < fre ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
      }
      g.set(c, row, v);
    }
  }
  return g;
}

void save_map_server(const OccupancyGrid& g, const std::string& yaml_path) {
  namespace fs = std::filesystem;
  const fs::path image = fs::path(yaml_path).replace_extension(".pgm");
  cv::Mat img(g.height(), g.width(), CV_8UC1);
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c) {
      const std::int8_t v = g.at(c, g.height() - 1 - r);
      img.at<unsigned char>(r, c) = v == OccupancyGrid::kOccupied ? 0 : (v == OccupancyGrid::kFree ? 254 : 205);
    }
  write_image_atomically(image.string(), img);
  std::ostringstream os;
  os.precision(17);
  os << "image: " << image.filename().string() << "\nresolution: " << g.resolution() << "\norigin: ["
     << g.origin().x() << ", " << g.origin().y() << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  write_file_atomically(yaml_path, os.str());
}

}  // namespace world
