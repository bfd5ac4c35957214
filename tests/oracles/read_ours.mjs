// The reference reader on a file our MCAP writer wrote (sim/logs/mcap_writer.h,
// through write_test_bag written-KIND): @mcap/core's stream reader with every
// CRC checked reads each record; its indexed reader (summary, chunk indexes,
// message indexes: how players seek) reads every message; each /scan
// message decodes with @foxglove/rosmsg2-serialization to what was written
// (ranges 1 + i / 100, 2, 3 at 1000 + 0.1 i s). Prints one line of counts;
// exits 1 on the first disagreement.
// Usage: node read_ours.mjs FILE.mcap
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { definitions } from "./ros2_definitions.mjs";

const require = createRequire(import.meta.url);
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("lz4js");
await zstd.isLoaded;

const bytes = readFileSync(process.argv[2]);
const decompressHandlers = {
  zstd: (data, size) => zstd.decompress(data, Number(size)),
  lz4: (data) => Uint8Array.from(lz4.decompress(data)),
};
const fail = (what) => {
  console.error(`read_ours.mjs: ${process.argv[2]}: ${what}`);
  process.exit(1);
};

// 1. Every record, CRCs checked.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true, includeChunks: true });
stream.append(bytes);
const records = {};
for (let r; (r = stream.nextRecord()) !== undefined;) records[r.type] = (records[r.type] ?? 0) + 1;
if (!stream.done()) fail("the stream reader did not reach the end");
for (const type of ["Header", "Schema", "Channel", "Message", "Chunk", "MessageIndex", "ChunkIndex", "Statistics",
                    "SummaryOffset", "DataEnd", "Footer"])
  if (!records[type]) fail(`no ${type} record`);

// 2. Through the summary and indexes.
const reader = await McapIndexedReader.Initialize({
  readable: { size: async () => BigInt(bytes.length), read: async (o, n) => bytes.subarray(Number(o), Number(o + n)) },
  decompressHandlers,
});
if (reader.header.profile !== "ros2") fail(`profile ${reader.header.profile}`);
const scanReader = new MessageReader(parse(definitions["sensor_msgs/msg/LaserScan"], { ros2: true }));
const topics = new Map([...reader.channelsById.values()].map((c) => [c.id, c.topic]));
let scans = 0, total = 0, last = -1n;
for await (const m of reader.readMessages()) {
  ++total;
  if (m.logTime < last) fail("messages out of log-time order");
  last = m.logTime;
  if (topics.get(m.channelId) !== "/scan") continue;
  const scan = scanReader.readMessage(m.data);
  const t = scan.header.stamp.sec + 1e-9 * scan.header.stamp.nanosec;
  const i = Math.round((t - 1000) * 10);
  if (Math.abs(scan.ranges[0] - (1 + i / 100)) > 1e-6 || scan.ranges[1] !== 2 || scan.ranges[2] !== 3)
    fail(`scan ${i} holds ${Array.from(scan.ranges)}`);
  ++scans;
}
const stats = reader.statistics;
if (!stats || stats.messageCount !== BigInt(total)) fail(`statistics say ${stats?.messageCount}, read ${total}`);
console.log(`chunks ${records.Chunk}, chunk indexes ${reader.chunkIndexes.length}, message indexes ${records.MessageIndex}, ` +
            `messages ${total}, scans ${scans}`);
