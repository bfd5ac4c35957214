// Fuzz target: the camera messages of a bag and their pixels
// (image_messages.h). The first byte picks the layout (Image, then its
// pixels as BGR; CompressedImage, then imdecode through the codecs module;
// CameraInfo) and the serialization (bit 2: ROS 1, else CDR); the rest is
// the message.

#include "fuzz_input.h"
#include "sim/logs/image_messages.h"
#include "world/input_error.h"

int fuzz_image(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string message = fuzz::bytes_of(data + 1, size - 1);
  const auto e = (data[0] & 4) ? sim::MessageEncoding::kRos1 : sim::MessageEncoding::kCdr;
  try {
    switch (data[0] % 4) {
      case 0:
      case 3: sim::image_to_bgr(sim::decode_image(message, "input.msg", "message", e), "input.msg", "message"); break;
      case 1:
        sim::compressed_to_bgr(sim::decode_compressed_image(message, "input.msg", "message", e), "input.msg", "message");
        break;
      default: sim::decode_camera_info(message, "input.msg", "message", e); break;
    }
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_image)
