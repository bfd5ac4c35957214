#include "sim/logs/mcap_writer.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "sim/logs/crc32.h"

namespace sim {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;

// Little-endian fields (MCAP's, and every machine's we build for).
class Fields {
 public:
  template <typename T>
  Fields& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s_.append(b, sizeof(T));
    return *this;
  }
  Fields& text(const std::string& t) {
    put<std::uint32_t>(static_cast<std::uint32_t>(t.size()));
    s_ += t;
    return *this;
  }
  Fields& raw(const std::string& bytes) {
    s_ += bytes;
    return *this;
  }
  const std::string& str() const { return s_; }

 private:
  std::string s_;
};

std::string record(std::uint8_t op, const std::string& content) {
  return Fields().put(op).put<std::uint64_t>(content.size()).raw(content).str();
}

std::string string_map(const std::map<std::string, std::string>& m) {
  Fields entries;
  for (const auto& [k, v] : m) entries.text(k).text(v);
  return Fields().text(entries.str()).str();  // byte length, then the entries
}

std::string compress(const std::string& plain, const std::string& compression) {
  if (compression.empty()) return plain;
  if (compression == "zstd") {
    std::string out(ZSTD_compressBound(plain.size()), '\0');
    const std::size_t n = ZSTD_compress(out.data(), out.size(), plain.data(), plain.size(), 3);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  if (compression == "lz4") {
    std::string out(LZ4F_compressFrameBound(plain.size(), nullptr), '\0');
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), plain.data(), plain.size(), nullptr);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
    out.resize(n);
    return out;
  }
  throw std::invalid_argument("McapWriter: compression '" + compression + "' (expected zstd, lz4 or none)");
}

}  // namespace

McapWriter::McapWriter(const McapWriterOptions& options) : options_(options) {
  compress("", options_.compression);  // an unknown compression fails now, not at the first chunk
  out_.assign(kMagic, kMagicSize);
  out_ += record(0x01, Fields().text(options_.profile).text(options_.library).str());
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back({id, name, encoding, data});
  out_ += record(0x03, Fields().put(id).text(name).text(encoding).text(data).str());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  channels_.push_back({id, schema_id, topic, message_encoding, metadata});
  out_ += record(0x04, Fields().put(id).put(schema_id).text(topic).text(message_encoding).raw(string_map(metadata)).str());
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::string& data) {
  chunk_message_index_[channel] += Fields().put(log_time).put<std::uint64_t>(chunk_.size()).str();
  chunk_ += record(0x05, Fields().put(channel).put(sequence_++).put(log_time).put(publish_time).raw(data).str());
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  ++counts_[channel];
  ++messages_;
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  if (chunk_.size() >= options_.chunk_size) close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_.empty()) return;
  const std::string data = compress(chunk_, options_.compression);
  const std::uint32_t crc = crc32(chunk_.data(), chunk_.size());
  const std::uint64_t chunk_at = out_.size();
  out_ += record(0x06, Fields().put(chunk_start_).put(chunk_end_).put<std::uint64_t>(chunk_.size()).put(crc)
                           .text(options_.compression).put<std::uint64_t>(data.size()).raw(data).str());
  const std::uint64_t chunk_length = out_.size() - chunk_at;
  const std::uint64_t indexes_at = out_.size();
  Fields offsets;
  for (const auto& [channel, entries] : chunk_message_index_) {
    offsets.put(channel).put<std::uint64_t>(out_.size());
    out_ += record(0x07, Fields().put(channel).text(entries).str());
  }
  chunk_indexes_.push_back(record(
      0x08, Fields().put(chunk_start_).put(chunk_end_).put(chunk_at).put(chunk_length).text(offsets.str())
                .put<std::uint64_t>(out_.size() - indexes_at).text(options_.compression)
                .put<std::uint64_t>(data.size()).put<std::uint64_t>(chunk_.size()).str()));
  ++chunks_;
  chunk_.clear();
  chunk_message_index_.clear();
  chunk_start_ = ~0ull;
  chunk_end_ = 0;
}

std::string McapWriter::finish() {
  close_chunk();
  out_ += record(0x0F, Fields().put(crc32(out_.data(), out_.size())).str());
  // The summary: groups of schemas, channels, statistics, chunk indexes, each
  // listed in a Summary Offset record.
  const std::uint64_t summary_at = out_.size();
  std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;
  const auto group = [&](std::uint8_t op, const std::string& records) {
    if (records.empty()) return;
    groups.push_back({op, {out_.size(), records.size()}});
    out_ += records;
  };
  std::string s;
  for (const Schema& x : schemas_) s += record(0x03, Fields().put(x.id).text(x.name).text(x.encoding).text(x.data).str());
  group(0x03, s);
  s.clear();
  for (const Channel& c : channels_)
    s += record(0x04, Fields().put(c.id).put(c.schema_id).text(c.topic).text(c.encoding).raw(string_map(c.metadata)).str());
  group(0x04, s);
  Fields counts;
  for (const auto& [id, n] : counts_) counts.put(id).put(n);
  group(0x0B, record(0x0B, Fields().put(messages_).put(static_cast<std::uint16_t>(schemas_.size()))
                               .put(static_cast<std::uint32_t>(channels_.size())).put<std::uint32_t>(0).put<std::uint32_t>(0)
                               .put(chunks_).put(messages_ ? first_time_ : 0).put(last_time_).text(counts.str()).str()));
  s.clear();
  for (const std::string& c : chunk_indexes_) s += c;
  group(0x08, s);
  const std::uint64_t offsets_at = out_.size();
  for (const auto& [op, where] : groups) out_ += record(0x0E, Fields().put(op).put(where.first).put(where.second).str());
  // The footer; its CRC covers the summary up to and including its own two offsets.
  std::string footer = record(0x02, Fields().put(summary_at).put(offsets_at).put<std::uint32_t>(0).str());
  out_ += footer.substr(0, footer.size() - 4);
  const std::uint32_t crc = crc32(out_.data() + summary_at, out_.size() - summary_at);
  out_ += Fields().put(crc).str();
  out_.append(kMagic, kMagicSize);
  return std::move(out_);
}

}  // namespace sim
