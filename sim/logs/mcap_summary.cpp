#include "sim/logs/mcap_summary.h"

#include <cstring>
#include <fstream>
#include <map>

#include "sim/logs/crc32.h"
#include "world/input_error.h"
#include "world/input_file.h"

namespace sim {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";

// Bounds-checked little-endian fields of one block read from the file.
class Block {
 public:
  Block(std::string bytes, const std::string& file, std::uint64_t offset)
      : b_(std::move(bytes)), file_(file), offset_(offset) {}
  template <typename T>
  T scalar() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = scalar<std::uint32_t>();
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void skip(std::uint64_t n) {
    need(n);
    pos_ += static_cast<std::size_t>(n);
  }
  std::size_t pos() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }
  bool done() const { return pos_ >= b_.size(); }
  const std::string& bytes() const { return b_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw world::InputError(file_, 0, "offset " + std::to_string(offset_ + pos_), "expected " + what);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) fail(std::to_string(n) + " more bytes in the record (the summary or an index is damaged)");
  }
  std::string b_;
  const std::string& file_;
  std::uint64_t offset_;
  std::size_t pos_ = 0;
};

std::string read_at(std::ifstream& in, std::uint64_t offset, std::uint64_t size, std::uint64_t file_size,
                    const std::string& path) {
  if (offset > file_size || size > file_size - offset)
    throw world::InputError(path, 0, "offset " + std::to_string(offset),
                            "expected " + std::to_string(size) + " bytes within the file (a summary offset is damaged)");
  std::string s(static_cast<std::size_t>(size), '\0');
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(s.data(), static_cast<std::streamsize>(size));
  if (!in) throw world::InputError(path, 0, "offset " + std::to_string(offset), "expected to read the file there");
  return s;
}

struct ChunkIndex {
  std::uint64_t end = 0;           // chunk start + chunk length: its message indexes follow
  std::uint64_t index_length = 0;  // bytes of message index records
  bool indexed = false;            // message_index_offsets not empty
};

}  // namespace

std::optional<std::vector<McapTopicSummary>> read_mcap_summary(const std::string& path) {
  world::check_input_file(path, "an MCAP file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  constexpr std::uint64_t kFooter = 1 + 8 + 20;
  if (size < 8 + kFooter + 8) return std::nullopt;  // the full read says what is wrong
  Block tail(read_at(in, size - kFooter - 8, kFooter + 8, size, path), path, size - kFooter - 8);
  if (tail.bytes().compare(kFooter, 8, kMagic, 8) != 0 || tail.bytes()[0] != 0x02) return std::nullopt;
  tail.skip(9);
  const auto summary_start = tail.scalar<std::uint64_t>();
  tail.scalar<std::uint64_t>();
  const auto summary_crc = tail.scalar<std::uint32_t>();
  if (summary_start == 0) return std::nullopt;
  const std::uint64_t footer_at = size - kFooter - 8;
  if (summary_start > footer_at) tail.fail("summary_start before the footer");
  Block s(read_at(in, summary_start, footer_at - summary_start, size, path), path, summary_start);
  if (summary_crc != 0) {
    const std::string covered = s.bytes() + tail.bytes().substr(0, 25);
    if (crc32(covered.data(), covered.size()) != summary_crc) s.fail("the summary's CRC32 to match (the file is corrupt)");
  }
  std::map<std::uint16_t, std::string> schemas;
  std::map<std::uint16_t, McapTopicSummary> channels;
  std::map<std::uint16_t, std::uint16_t> schema_of;  // channel -> schema (the groups may come in any order)
  std::vector<ChunkIndex> chunks;
  std::optional<std::uint64_t> message_count;
  while (!s.done()) {
    const auto op = s.scalar<std::uint8_t>();
    const auto len = s.scalar<std::uint64_t>();
    const std::size_t start = s.pos();
    if (op == 0x03) {
      const auto id = s.scalar<std::uint16_t>();
      schemas[id] = s.text();
    } else if (op == 0x04) {
      McapTopicSummary t;
      t.channel = s.scalar<std::uint16_t>();
      schema_of[t.channel] = s.scalar<std::uint16_t>();
      t.topic = s.text();
      t.message_encoding = s.text();
      channels[t.channel] = t;
    } else if (op == 0x08) {
      ChunkIndex c;
      s.skip(16);
      const auto chunk_start = s.scalar<std::uint64_t>();
      const auto chunk_length = s.scalar<std::uint64_t>();
      if (chunk_start > size || chunk_length > size - chunk_start) s.fail("a chunk index within the file");
      c.end = chunk_start + chunk_length;
      const auto offsets_bytes = s.scalar<std::uint32_t>();  // message_index_offsets
      c.indexed = offsets_bytes > 0;
      s.skip(offsets_bytes);
      c.index_length = s.scalar<std::uint64_t>();
      chunks.push_back(c);
    } else if (op == 0x0B) {
      message_count = s.scalar<std::uint64_t>();
    }
    s.seek(start);
    s.skip(len);
  }
  if (chunks.empty() || !message_count) return std::nullopt;
  std::uint64_t indexed = 0;
  for (const ChunkIndex& c : chunks) {
    if (!c.indexed) return std::nullopt;
    Block ix(read_at(in, c.end, c.index_length, size, path), path, c.end);
    while (!ix.done()) {
      const auto op = ix.scalar<std::uint8_t>();
      const auto len = ix.scalar<std::uint64_t>();
      const std::size_t start = ix.pos();
      if (op != 0x07) ix.fail("a Message Index record (opcode 0x07) after the chunk");
      const auto id = ix.scalar<std::uint16_t>();
      const auto it = channels.find(id);
      if (it == channels.end()) ix.fail("a channel of the summary, got id " + std::to_string(id));
      const auto bytes = ix.scalar<std::uint32_t>();
      if (bytes % 16 != 0) ix.fail("index entries of 16 bytes");
      for (std::uint32_t k = 0; k < bytes / 16; ++k) {
        const auto time = ix.scalar<std::uint64_t>();
        ix.scalar<std::uint64_t>();
        McapTopicSummary& t = it->second;
        if (t.count == 0 || time < t.first_time) t.first_time = time;
        if (t.count == 0 || time > t.last_time) t.last_time = time;
        ++t.count;
        ++indexed;
      }
      ix.seek(start);
      ix.skip(len);
    }
  }
  if (indexed != *message_count) return std::nullopt;  // messages outside chunks: only a full read sees them
  std::vector<McapTopicSummary> out;
  for (auto& [id, t] : channels) {
    const auto schema = schemas.find(schema_of[id]);
    t.type = schema == schemas.end() ? "" : schema->second;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace sim
