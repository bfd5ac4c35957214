// The oracle conversions of issue 29 ("Prove it against someone else's
// code"): a ROS 1 bag read with @foxglove/rosbag, its messages turned into
// their ROS 2 forms and serialized as CDR by @foxglove/rosmsg2-serialization
// (and @foxglove/cdr), written as
//   mcap OUT.mcap   a ROS 2 MCAP file by @mcap/core, zstd chunks
//                   (@foxglove/wasm-zstd), message indexes and summary;
//   mcap-lz4 OUT    the same with lz4 chunks (lz4js: LZ4 frames, pure JS);
//   mcap-plain OUT  no chunks: messages in the data section, a summary
//                   without chunk or message indexes;
//   cdr OUT.jsonl   one JSON line per message (topic, type, log time in ns,
//                   CDR bytes in base64), for write_db3.py to store in a
//                   rosbag2 SQLite3 file; its /tf messages big-endian,
//                   written field by field with @foxglove/cdr.
// What changes on the way is what a ROS 2 recording of the same drive
// would hold: frame names without tf 1's leading '/', the header's seq
// gone, the laser's static transform once on /tf_static (ROS 1 republished
// it on /tf at 10 Hz). Log times are the ROS 1 record times.
// Usage: node ros1_to_ros2.mjs mcap|mcap-lz4|mcap-plain|cdr IN.bag OUT
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import { CdrWriter, EncapsulationKind } from "@foxglove/cdr";
import { McapWriter } from "@mcap/core";
import { definitions } from "./ros2_definitions.mjs";

const require = createRequire(import.meta.url);
const { Bag } = require("@foxglove/rosbag");
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("lz4js");

const [mode, input, output] = process.argv.slice(2);
if (!["mcap", "mcap-lz4", "mcap-plain", "cdr"].includes(mode) || !input || !output) {
  console.error("usage: node ros1_to_ros2.mjs mcap|mcap-lz4|mcap-plain|cdr IN.bag OUT");
  process.exit(2);
}

const bytes = readFileSync(input);
const bag = new Bag({
  read: async (offset, length) => bytes.subarray(offset, offset + length),
  size: () => bytes.length,
});
await bag.open();

const writers = Object.fromEntries(
  Object.entries(definitions).map(([type, text]) => [type, new MessageWriter(parse(text, { ros2: true }))]),
);
const frame = (f) => (f.startsWith("/") ? f.slice(1) : f);
const stamp = (t) => ({ sec: t.sec, nanosec: t.nsec });
const header = (h) => ({ stamp: stamp(h.stamp), frame_id: frame(h.frame_id) });
const transform = (t) => ({ header: header(t.header), child_frame_id: frame(t.child_frame_id), transform: t.transform });

// Each ROS 1 message as [topic, ROS 2 type, ROS 2 message], or none.
let staticSent = false;
function convert(event) {
  const m = event.message;
  const type = bag.connections.get(event.connectionId).type;
  if (type === "sensor_msgs/LaserScan") return [[event.topic, "sensor_msgs/msg/LaserScan", { ...m, header: header(m.header) }]];
  if (type === "tf/tfMessage" || type === "tf2_msgs/TFMessage") {
    const transforms = m.transforms.map(transform);
    const isStatic = (t) => t.header.frame_id === "base_link" && t.child_frame_id === "laser";
    const out = [];
    if (transforms.some(isStatic) && !staticSent) {
      out.push(["/tf_static", "tf2_msgs/msg/TFMessage", { transforms: transforms.filter(isStatic) }]);
      staticSent = true;
    }
    const moving = transforms.filter((t) => !isStatic(t));
    if (moving.length > 0) out.push(["/tf", "tf2_msgs/msg/TFMessage", { transforms: moving }]);
    return out;
  }
  return [];
}

// TFMessage by hand in big-endian CDR: @foxglove/cdr aligns as XCDR1 does.
function tfBigEndian(msg) {
  const w = new CdrWriter({ kind: EncapsulationKind.CDR_BE });
  w.sequenceLength(msg.transforms.length);
  for (const t of msg.transforms) {
    w.int32(t.header.stamp.sec);
    w.uint32(t.header.stamp.nanosec);
    w.string(t.header.frame_id);
    w.string(t.child_frame_id);
    const { translation: p, rotation: q } = t.transform;
    for (const v of [p.x, p.y, p.z, q.x, q.y, q.z, q.w]) w.float64(v);
  }
  return w.data;
}

const nanoseconds = (t) => BigInt(t.sec) * 1000000000n + BigInt(t.nsec);
const messages = [];  // [topic, type, log time, CDR bytes]
for await (const event of bag.messageIterator()) {
  for (const [topic, type, msg] of convert(event)) {
    const cdr = mode === "cdr" && type === "tf2_msgs/msg/TFMessage" ? tfBigEndian(msg) : writers[type].writeMessage(msg);
    messages.push([topic, type, nanoseconds(event.timestamp), cdr]);
  }
}

if (mode === "cdr") {
  const lines = messages.map(([topic, type, time, cdr]) =>
    JSON.stringify({ topic, type, timestamp: time.toString(), data: Buffer.from(cdr).toString("base64") }));
  writeFileSync(output, lines.join("\n") + "\n");
} else {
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
    useChunks: mode !== "mcap-plain",
    useChunkIndex: mode !== "mcap-plain",
    useMessageIndex: mode !== "mcap-plain",
    useSummaryOffsets: true,
    chunkSize: 1024 * 1024,
    compressChunk: (data) => mode === "mcap-lz4"
      ? { compression: "lz4", compressedData: lz4.compress(data) }
      : { compression: "zstd", compressedData: zstd.compress(data, 3) },
  });
  await writer.start({ profile: "ros2", library: "dsmcl oracle (@mcap/core)" });
  const channels = new Map();
  for (const [topic, type] of messages) {
    if (channels.has(topic)) continue;
    const schemaId = await writer.registerSchema({
      name: type, encoding: "ros2msg", data: new TextEncoder().encode(definitions[type]),
    });
    channels.set(topic, await writer.registerChannel({
      topic, schemaId, messageEncoding: "cdr", metadata: new Map([["offered_qos_profiles", ""]]),
    }));
  }
  let sequence = 0;
  for (const [topic, , time, data] of messages)
    await writer.addMessage({ channelId: channels.get(topic), sequence: sequence++, logTime: time, publishTime: time, data });
  await writer.end();
  writeFileSync(output, Buffer.concat(parts));
}
