#pragma once
// Handmade MCAP files for the reader's tests, written to the spec
// (mcap.dev/spec) record by record: header, schemas and channels, messages
// in chunks (none, zstd, lz4) each followed by its message indexes, data
// end with the data section's CRC, and a summary (schemas, channels,
// statistics, chunk indexes) unless asked for none. Each fault a test needs
// (a wrong CRC, a compression nobody knows) is an option.

#include <zstd.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bag_writer.h"
#include "sim/logs/crc32.h"

namespace mcap_test {

using bag_test::Bytes;

inline std::string str(const std::string& s) { return Bytes().text(s).str(); }

inline std::string record(std::uint8_t op, const std::string& content) {
  return Bytes().put(op).put<std::uint64_t>(content.size()).raw(content).str();
}

struct Channel {
  std::uint16_t id;
  std::string topic, type;  // type: the schema's name, e.g. sensor_msgs/msg/LaserScan
  std::string encoding = "cdr";
};

struct Message {
  std::uint16_t channel;
  std::uint64_t log_time;  // nanoseconds
  std::string data;
};

struct Options {
  std::string compression = "zstd";  // "", "zstd", "lz4" or anything (a fault)
  bool chunk_crc = true;
  bool summary = true;
  std::uint32_t corrupt_chunk_crc = 0;  // XORed into the first chunk's CRC
  std::uint64_t chunk_size_delta = 0;   // added to the first chunk's records length
};

inline std::string compress_zstd(const std::string& plain) {
  std::string out(ZSTD_compressBound(plain.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), plain.data(), plain.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error("zstd compression failed");
  out.resize(n);
  return out;
}

inline std::string schema_record(const Channel& c) {
  return record(0x03, Bytes().put<std::uint16_t>(c.id).raw(str(c.type)).raw(str("ros2msg")).raw(str("(definition)")).str());
}

inline std::string channel_record(const Channel& c) {
  const std::string metadata = str("offered_qos_profiles") + str("");
  return record(0x04, Bytes().put<std::uint16_t>(c.id).put<std::uint16_t>(c.id).raw(str(c.topic)).raw(str(c.encoding))
                          .put<std::uint32_t>(static_cast<std::uint32_t>(metadata.size())).raw(metadata).str());
}

inline std::string message_record(const Message& m, std::uint32_t sequence) {
  return record(0x05, Bytes().put(m.channel).put(sequence).put(m.log_time).put(m.log_time).raw(m.data).str());
}

// A file: schema and channel i share the id of channels[i] (ids from 1).
inline std::string make_mcap(const std::vector<Channel>& channels, const std::vector<std::vector<Message>>& chunks,
                             const Options& o = {}) {
  std::string f = "\x89MCAP0\r\n";
  f += record(0x01, str("ros2") + str("dsmcl tests"));
  for (const Channel& c : channels) f += schema_record(c) + channel_record(c);
  std::vector<std::string> chunk_indexes;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t total = 0, first_time = 0, last_time = 0;
  std::uint32_t sequence = 0;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    std::string plain;
    std::map<std::uint16_t, std::string> index;  // channel -> (time, offset) entries
    std::uint64_t start = ~0ull, end = 0;
    for (const Message& m : chunks[k]) {
      index[m.channel] += Bytes().put(m.log_time).put<std::uint64_t>(plain.size()).str();
      plain += message_record(m, sequence++);
      start = std::min(start, m.log_time);
      end = std::max(end, m.log_time);
      ++counts[m.channel];
      if (total++ == 0 || m.log_time < first_time) first_time = m.log_time;
      last_time = std::max(last_time, m.log_time);
    }
    const std::string data = o.compression == "zstd" ? compress_zstd(plain)
                             : o.compression == "lz4" ? bag_test::compress_lz4(plain) : plain;
    std::uint32_t crc = o.chunk_crc ? sim::crc32(plain.data(), plain.size()) : 0;
    if (k == 0) crc ^= o.corrupt_chunk_crc;
    const std::uint64_t length = data.size() + (k == 0 ? o.chunk_size_delta : 0);
    const std::size_t chunk_at = f.size();
    f += record(0x06, Bytes().put(chunks[k].empty() ? 0 : start).put(end).put<std::uint64_t>(plain.size()).put(crc)
                          .raw(str(o.compression)).put(length).raw(data).str());
    const std::size_t chunk_length = f.size() - chunk_at;
    Bytes offsets;
    for (const auto& [channel, entries] : index) {
      offsets.put(channel).put<std::uint64_t>(f.size());
      f += record(0x07, Bytes().put(channel).put<std::uint32_t>(static_cast<std::uint32_t>(entries.size())).raw(entries).str());
    }
    chunk_indexes.push_back(record(0x08, Bytes().put(start).put(end).put<std::uint64_t>(chunk_at)
                                             .put<std::uint64_t>(chunk_length)
                                             .put<std::uint32_t>(static_cast<std::uint32_t>(offsets.str().size()))
                                             .raw(offsets.str()).put<std::uint64_t>(f.size() - chunk_at - chunk_length)
                                             .raw(str(o.compression)).put<std::uint64_t>(data.size())
                                             .put<std::uint64_t>(plain.size()).str()));
  }
  f += record(0x0F, Bytes().put(sim::crc32(f.data(), f.size())).str());
  const std::size_t summary_at = f.size();
  if (o.summary) {
    for (const Channel& c : channels) f += schema_record(c);
    for (const Channel& c : channels) f += channel_record(c);
    Bytes per_channel;
    for (const auto& [id, n] : counts) per_channel.put(id).put(n);
    f += record(0x0B, Bytes().put(total).put<std::uint16_t>(static_cast<std::uint16_t>(channels.size()))
                          .put<std::uint32_t>(static_cast<std::uint32_t>(channels.size())).put<std::uint32_t>(0)
                          .put<std::uint32_t>(0).put<std::uint32_t>(static_cast<std::uint32_t>(chunks.size()))
                          .put(first_time).put(last_time)
                          .put<std::uint32_t>(static_cast<std::uint32_t>(per_channel.str().size())).raw(per_channel.str()).str());
    for (const std::string& ci : chunk_indexes) f += ci;
  }
  const std::uint64_t summary_start = o.summary ? summary_at : 0;
  const std::string footer_head = Bytes().put<std::uint8_t>(0x02).put<std::uint64_t>(20).put(summary_start)
                                      .put<std::uint64_t>(0).str();
  f += footer_head;
  const std::uint32_t summary_crc =
      o.summary ? sim::crc32(f.data() + summary_at, f.size() - summary_at) : 0;
  f += Bytes().put(summary_crc).str();
  f += "\x89MCAP0\r\n";
  return f;
}

}  // namespace mcap_test
