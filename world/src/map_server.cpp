#include "world/map_server.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "world/atomic_file.h"
#include "world/input_error.h"
#include "world/yaml_reader.h"

namespace world {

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
  const cv::Mat img = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  if (img.empty()) image_key.fail("cannot read image (expected a PGM or PNG): " + image_path);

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
