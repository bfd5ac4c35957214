// Fuzz target: the CDR (XCDR1) message decoders. The first byte picks the
// layout (LaserScan, TFMessage, Odometry, PoseStamped, with covariance),
// the rest is the message, encapsulation header first.

#include "fuzz_input.h"
#include "sim/logs/ros_messages.h"
#include "world/input_error.h"

int fuzz_cdr(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string message = fuzz::bytes_of(data + 1, size - 1);
  const auto cdr = sim::MessageEncoding::kCdr;
  try {
    switch (data[0] % 5) {
      case 0: sim::decode_laser_scan(message, "input.cdr", "message", cdr); break;
      case 1: sim::decode_tf_message(message, "input.cdr", "message", cdr); break;
      case 2: sim::decode_odometry(message, "input.cdr", "message", cdr); break;
      default: sim::decode_pose_stamped(message, "input.cdr", "message", data[0] % 5 == 4, cdr); break;
    }
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_cdr)
