// The ROS 2 message definitions (the .msg text, each dependency after a
// "MSG: package/Type" line, as rosbag2 stores them in an MCAP schema) of the
// messages the oracle bags hold; field order as in ros2/common_interfaces.
const time = `int32 sec
uint32 nanosec`;
const header = `builtin_interfaces/Time stamp
string frame_id`;
const sep = "================================================================================\n";
const dep = (name, text) => `${sep}MSG: ${name}\n${text}\n`;

const vector3 = `float64 x
float64 y
float64 z`;
const quaternion = `float64 x 0
float64 y 0
float64 z 0
float64 w 1`;
const point = vector3;

const pose = `Point position
Quaternion orientation`;
const twist = `Vector3  linear
Vector3  angular`;
const roi = `uint32 x_offset
uint32 y_offset
uint32 height
uint32 width
bool do_rectify`;

export const definitions = {
  "sensor_msgs/msg/LaserScan":
    `std_msgs/Header header
float32 angle_min
float32 angle_max
float32 angle_increment
float32 time_increment
float32 scan_time
float32 range_min
float32 range_max
float32[] ranges
float32[] intensities
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time),
  "tf2_msgs/msg/TFMessage":
    `geometry_msgs/TransformStamped[] transforms
` + dep("geometry_msgs/TransformStamped", `std_msgs/Header header
string child_frame_id
Transform transform`) +
    dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time) +
    dep("geometry_msgs/Transform", `Vector3 translation
Quaternion rotation`) + dep("geometry_msgs/Vector3", vector3) + dep("geometry_msgs/Quaternion", quaternion),
  "geometry_msgs/msg/PoseStamped":
    `std_msgs/Header header
Pose pose
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time) +
    dep("geometry_msgs/Pose", `Point position
Quaternion orientation`) + dep("geometry_msgs/Point", point) + dep("geometry_msgs/Quaternion", quaternion),
  "nav_msgs/msg/Odometry":
    `std_msgs/Header header
string child_frame_id
geometry_msgs/PoseWithCovariance pose
geometry_msgs/TwistWithCovariance twist
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time) +
    dep("geometry_msgs/PoseWithCovariance", `Pose pose
float64[36] covariance`) + dep("geometry_msgs/Pose", pose) + dep("geometry_msgs/Point", point) +
    dep("geometry_msgs/Quaternion", quaternion) +
    dep("geometry_msgs/TwistWithCovariance", `Twist twist
float64[36] covariance`) + dep("geometry_msgs/Twist", twist) + dep("geometry_msgs/Vector3", vector3),
  "sensor_msgs/msg/Image":
    `std_msgs/Header header
uint32 height
uint32 width
string encoding
uint8 is_bigendian
uint32 step
uint8[] data
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time),
  "sensor_msgs/msg/CompressedImage":
    `std_msgs/Header header
string format
uint8[] data
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time),
  "sensor_msgs/msg/CameraInfo":
    `std_msgs/Header header
uint32 height
uint32 width
string distortion_model
float64[] d
float64[9]  k
float64[9]  r
float64[12] p
uint32 binning_x
uint32 binning_y
RegionOfInterest roi
` + dep("std_msgs/Header", header) + dep("builtin_interfaces/Time", time) + dep("sensor_msgs/RegionOfInterest", roi),
};
