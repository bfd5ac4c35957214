// A simulated run as the ROS 2 bag a robot with those sensors would have
// recorded (issue 29: camera images through the whole camera path): the
// run's CARMEN log (dsmcl run --record-log: ODOM, TRUEPOS, ROBOTLASER1,
// one CAMDET or CAMNODET line per camera frame) and its camera frames
// (dsmcl run --frames: frames/<camera>_<t>.png), serialized as CDR by
// @foxglove/rosmsg2-serialization and written by @mcap/core with zstd
// chunks (@foxglove/wasm-zstd), message indexes and a summary:
//   /odom             nav_msgs/msg/Odometry (odom -> base_link), also on /tf
//   /tf_static        base_link -> laser (the ROBOTLASER1 lines' mounting)
//   /scan             sensor_msgs/msg/LaserScan
//   /ground_truth     geometry_msgs/msg/PoseStamped (frame map)
//   /<camera>/camera_info           sensor_msgs/msg/CameraInfo (size; K all 0: uncalibrated)
//   /<camera>/image_raw             sensor_msgs/msg/Image rgb8       (mode raw)
//   /<camera>/image_raw/compressed  sensor_msgs/msg/CompressedImage png (mode png)
// Each frame's header stamp is its camera line's stamp; log times are the
// header stamps. The PNG files are decoded here with node's zlib (8-bit
// RGB or grey, every PNG row filter) for the raw images.
// Usage: node run_to_ros2.mjs raw|png RUN.log FRAMES_DIR OUT.mcap
import { readFileSync, writeFileSync } from "node:fs";
import { inflateSync } from "node:zlib";
import { createRequire } from "node:module";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import { McapWriter } from "@mcap/core";
import { definitions } from "./ros2_definitions.mjs";

const require = createRequire(import.meta.url);
const zstd = require("@foxglove/wasm-zstd");

const [mode, logPath, framesDir, output] = process.argv.slice(2);
if (!["raw", "png"].includes(mode) || !logPath || !framesDir || !output) {
  console.error("usage: node run_to_ros2.mjs raw|png RUN.log FRAMES_DIR OUT.mcap");
  process.exit(2);
}

const writers = Object.fromEntries(
  Object.entries(definitions).map(([type, text]) => [type, new MessageWriter(parse(text, { ros2: true }))]),
);

// Seconds as ROS 2 time, rounded to the nanosecond.
const nanoseconds = (t) => BigInt(Math.round(t * 1e9));
const rosTime = (ns) => ({ sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) });
const header = (ns, frame) => ({ stamp: rosTime(ns), frame_id: frame });
const quaternion = (theta) => ({ x: 0, y: 0, z: Math.sin(theta / 2), w: Math.cos(theta / 2) });
const zeros = (n) => new Array(n).fill(0);

// PNG (8-bit, colour type 0 grey or 2 RGB, not interlaced) to its pixels, top row first.
function decodePng(bytes, name) {
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!signature.every((b, i) => bytes[i] === b)) throw new Error(`${name}: not a PNG`);
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < bytes.length) {
    const length = bytes.readUInt32BE(pos);
    const type = bytes.toString("latin1", pos + 4, pos + 8);
    const data = bytes.subarray(pos + 8, pos + 8 + length);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const [depth, colour, , , interlace] = data.subarray(8, 13);
      if (depth !== 8 || (colour !== 0 && colour !== 2) || interlace !== 0)
        throw new Error(`${name}: expected an 8-bit grey or RGB PNG, not interlaced`);
      channels = colour === 2 ? 3 : 1;
    } else if (type === "IDAT") {
      idat.push(data);
    }
    pos += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (filter !== 0) throw new Error(`${name}: PNG row filter ${filter}`);
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, pixels: out };
}

// The frame file a camera line names: frames/<camera>_<stamp %08.2f>.png (scenarios/recorder.cpp).
const framePath = (camera, t) => `${framesDir}/${camera}_${t.toFixed(2).padStart(8, "0")}.png`;

const messages = [];  // [topic, type, log time ns, message]
const cameraInfoSent = new Set();
let odometry = null;
let mountSent = false;
for (const line of readFileSync(logPath, "utf8").split("\n")) {
  const f = line.trim().split(/\s+/);
  const n = (i) => Number(f[i]);
  if (f[0] === "ODOM") {
    const ns = nanoseconds(n(7));
    odometry = { x: n(1), y: n(2), theta: n(3) };
    const pose = { position: { x: n(1), y: n(2), z: 0 }, orientation: quaternion(n(3)) };
    messages.push(["/odom", "nav_msgs/msg/Odometry", ns, {
      header: header(ns, "odom"), child_frame_id: "base_link",
      pose: { pose, covariance: zeros(36) },
      twist: { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } }, covariance: zeros(36) },
    }]);
    messages.push(["/tf", "tf2_msgs/msg/TFMessage", ns, { transforms: [{
      header: header(ns, "odom"), child_frame_id: "base_link",
      transform: { translation: { ...pose.position }, rotation: pose.orientation },
    }] }]);
  } else if (f[0] === "TRUEPOS") {
    const ns = nanoseconds(n(7));
    messages.push(["/ground_truth", "geometry_msgs/msg/PoseStamped", ns, {
      header: header(ns, "map"), pose: { position: { x: n(1), y: n(2), z: 0 }, orientation: quaternion(n(3)) },
    }]);
  } else if (f[0] === "ROBOTLASER1") {
    const count = n(8);
    const ranges = Float32Array.from(f.slice(9, 9 + count).map(Number));
    const at = 9 + count + 1;  // after the remission count (0)
    const laser = { x: n(at), y: n(at + 1), theta: n(at + 2) }, robot = { x: n(at + 3), y: n(at + 4), theta: n(at + 5) };
    const ns = nanoseconds(n(at + 11));
    if (!mountSent) {
      // The laser in the robot frame, to the nanometre (as the CARMEN reader snaps it).
      const c = Math.cos(robot.theta), s = Math.sin(robot.theta), dx = laser.x - robot.x, dy = laser.y - robot.y;
      const snap = (v) => Math.round(v * 1e9) / 1e9;
      messages.push(["/tf_static", "tf2_msgs/msg/TFMessage", ns, { transforms: [{
        header: header(ns, "base_link"), child_frame_id: "laser",
        transform: { translation: { x: snap(c * dx + s * dy), y: snap(-s * dx + c * dy), z: 0 },
                     rotation: quaternion(snap(laser.theta - robot.theta)) },
      }] }]);
      mountSent = true;
    }
    const angleMin = n(2), fov = n(3), increment = n(4), rangeMax = n(5);
    messages.push(["/scan", "sensor_msgs/msg/LaserScan", ns, {
      header: header(ns, "laser"), angle_min: angleMin, angle_max: angleMin + fov, angle_increment: increment,
      time_increment: 0, scan_time: 0, range_min: 0.01, range_max: rangeMax, ranges, intensities: new Float32Array(0),
    }]);
  } else if (f[0] === "CAMDET" || f[0] === "CAMNODET") {
    const camera = f[1], t = n(f[0] === "CAMDET" ? 6 : 2), ns = nanoseconds(t);
    const file = readFileSync(framePath(camera, t));
    const image = decodePng(file, framePath(camera, t));
    if (!cameraInfoSent.has(camera)) {
      messages.push([`/${camera}/camera_info`, "sensor_msgs/msg/CameraInfo", ns, {
        header: header(ns, camera), height: image.height, width: image.width, distortion_model: "plumb_bob",
        d: zeros(5), k: zeros(9), r: zeros(9), p: zeros(12), binning_x: 0, binning_y: 0,
        roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
      }]);
      cameraInfoSent.add(camera);
    }
    if (mode === "raw") {
      messages.push([`/${camera}/image_raw`, "sensor_msgs/msg/Image", ns, {
        header: header(ns, camera), height: image.height, width: image.width,
        encoding: image.channels === 3 ? "rgb8" : "mono8", is_bigendian: 0, step: image.width * image.channels,
        data: new Uint8Array(image.pixels),
      }]);
    } else {
      messages.push([`/${camera}/image_raw/compressed`, "sensor_msgs/msg/CompressedImage", ns, {
        header: header(ns, camera), format: "png", data: new Uint8Array(file),
      }]);
    }
  }
}
if (odometry === null) throw new Error(`${logPath}: no ODOM lines`);

await zstd.isLoaded;
const parts = [];
let position = 0n;
const writable = {
  position: () => position,
  write: async (buffer) => {
    parts.push(Buffer.from(buffer));
    position += BigInt(buffer.byteLength);
  },
};
const writer = new McapWriter({
  writable,
  useStatistics: true,
  useChunks: true,
  useChunkIndex: true,
  useMessageIndex: true,
  useSummaryOffsets: true,
  chunkSize: 4 * 1024 * 1024,
  compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
});
await writer.start({ profile: "ros2", library: "dsmcl oracle (@mcap/core)" });
const channels = new Map();
const schemas = new Map();
for (const [topic, type] of messages) {
  if (channels.has(topic)) continue;
  if (!schemas.has(type))
    schemas.set(type, await writer.registerSchema({ name: type, encoding: "ros2msg", data: new TextEncoder().encode(definitions[type]) }));
  channels.set(topic, await writer.registerChannel({
    topic, schemaId: schemas.get(type), messageEncoding: "cdr", metadata: new Map([["offered_qos_profiles", ""]]),
  }));
}
let sequence = 0;
for (const [topic, type, time, msg] of messages)
  await writer.addMessage({ channelId: channels.get(topic), sequence: sequence++, logTime: time, publishTime: time,
                            data: writers[type].writeMessage(msg) });
await writer.end();
writeFileSync(output, Buffer.concat(parts));
