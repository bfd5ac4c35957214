#include "sim/logs/mcap_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <string_view>
#include <cstdio>
#include <cstring>

#include "sim/logs/crc32.h"
#include "sim/logs/decompress.h"
#include "world/input_error.h"
#include "world/input_file.h"

namespace sim {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;
constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
                       kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08, kAttachment = 0x09,
                       kStatistics = 0x0B, kMetadata = 0x0C, kDataEnd = 0x0F;

std::string hex_opcode(std::uint8_t op) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02x", op);
  return b;
}

// Where a record is, for messages: "opcode 0x06 at offset 1234", and inside
// a chunk "... at offset 12 of the chunk at offset 1234".
struct Place {
  std::uint8_t op = 0;
  std::size_t offset = 0;
  std::size_t chunk = 0;  // the chunk record's file offset; 0: not in a chunk
  bool in_chunk = false;
  std::string str() const {
    std::string s = "opcode " + hex_opcode(op) + " at offset " + std::to_string(offset);
    if (in_chunk) s += " of the chunk at offset " + std::to_string(chunk);
    return s;
  }
};

// The fields of one record's content, read in order within its bounds.
class Fields {
 public:
  Fields(const char* p, std::size_t n, const std::string& file, const Place& place)
      : p_(p), n_(n), file_(file), place_(place) {}

  template <typename T>
  T scalar() {
    need(sizeof(T), "a field");
    T v;
    std::memcpy(&v, p_ + pos_, sizeof(T));  // MCAP is little-endian, as is every machine we build for
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(std::uint64_t n, const char* what) {
    need(n, what);
    std::string s(p_ + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::string text() { return bytes(scalar<std::uint32_t>(), "a string within its record"); }
  std::map<std::string, std::string> string_map() {
    Fields m = sub(scalar<std::uint32_t>(), "a map within its record");
    std::map<std::string, std::string> out;
    while (!m.done()) {
      std::string k = m.text();
      out[k] = m.text();
    }
    return out;
  }
  // A uint32 byte-length-prefixed block (an array or map) as fields of its own.
  Fields sub(std::uint32_t n, const char* what) {
    need(n, what);
    Fields f(p_ + pos_, n, file_, place_);
    pos_ += n;
    return f;
  }
  std::string rest() { return bytes(n_ - pos_, "the rest"); }
  std::size_t remaining() const { return n_ - pos_; }
  bool done() const { return pos_ == n_; }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& expected) const {
    throw world::InputError(file_, 0, place_.str(), "expected " + expected);
  }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > n_ - pos_)
      fail(std::string(what) + ": " + std::to_string(n) + " bytes at field offset " + std::to_string(pos_) +
           ", only " + std::to_string(n_ - pos_) + " left in the record");
  }
  const char* p_;
  std::size_t n_;
  const std::string& file_;
  const Place& place_;
  std::size_t pos_ = 0;
};

}  // namespace

// The file's bytes: mapped read-only (the kernel pages them in and out),
// or, for what cannot be mapped (a pipe) and read_bytes, a copy.
struct McapFile::Bytes {
  std::string copy;
  void* map = nullptr;
  std::size_t map_size = 0;
  std::string_view view;
  Bytes() = default;
  Bytes(const Bytes&) = delete;
  Bytes& operator=(const Bytes&) = delete;
  ~Bytes() {
    if (map) munmap(map, map_size);
  }
};

class McapParser {
 public:
  McapParser(McapFile& f, std::string_view bytes, const McapReadOptions& options)
      : f_(f), b_(bytes), options_(options) {}

  void parse() {
    if (b_.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
      const bool other = b_.compare(0, 5, kMagic, 5) == 0;
      throw world::InputError(f_.name_, 0, "", other ? "expected MCAP major version 0 ('0' after \\x89MCAP)"
                                                     : "expected an MCAP file (starting \\x89MCAP0\\r\\n)");
    }
    std::size_t pos = kMagicSize;
    bool first = true;
    while (true) {  // the data section, up to Data End
      const Place at{next_op(pos), pos};
      const auto [body, size] = record_at(pos, at);
      Fields r(body, size, f_.name_, at);
      if (first && at.op != kHeader) r.fail("a Header record first");
      first = false;
      if (at.op == kDataEnd) {
        check_crc(r.scalar<std::uint32_t>(), 0, at.offset, "data section", at);
        break;
      }
      data_record(r, at);
    }
    summary(pos);
    std::stable_sort(f_.messages_.begin(), f_.messages_.end(),
                     [](const McapMessage& a, const McapMessage& b) { return a.log_time < b.log_time; });
  }

 private:
  std::uint8_t next_op(std::size_t pos) const {
    if (b_.size() - pos < 9)
      throw world::InputError(f_.name_, 0, "offset " + std::to_string(pos),
                              "expected a record (opcode and length): the file is truncated");
    return static_cast<std::uint8_t>(b_[pos]);
  }

  // The content of the record at pos (its opcode read), advancing pos past it.
  std::pair<const char*, std::size_t> record_at(std::size_t& pos, const Place& at) const {
    std::uint64_t len;
    std::memcpy(&len, b_.data() + pos + 1, 8);
    const std::size_t left = b_.size() - pos - 9;
    if (len > left)
      throw world::InputError(f_.name_, 0, at.str(),
                              "expected " + std::to_string(len) + " bytes of record content, only " +
                                  std::to_string(left) + " left in the file (truncated, or a corrupt length)");
    const char* body = b_.data() + pos + 9;
    pos += 9 + static_cast<std::size_t>(len);
    return {body, static_cast<std::size_t>(len)};
  }

  void check_crc(std::uint32_t stored, std::size_t from, std::size_t to, const char* what, const Place& at) const {
    if (stored == 0) return;  // 0: the writer did not compute it
    const std::uint32_t actual = crc32(b_.data() + from, to - from);
    if (actual != stored) {
      char m[160];
      std::snprintf(m, sizeof m, "the %s's CRC32 0x%08x, computed 0x%08x (the file is corrupt)", what, stored, actual);
      throw world::InputError(f_.name_, 0, at.str(), std::string("expected ") + m);
    }
  }

  void data_record(Fields& r, const Place& at) {
    switch (at.op) {
      case kHeader:
        f_.profile_ = r.text();
        f_.library_ = r.text();
        break;
      case kSchema: schema(r); break;
      case kChannel: channel(r); break;
      case kMessage: message(r, at); break;
      case kChunk: chunk(r, at); break;
      case kMessageIndex: message_index(r); break;
      case kAttachment: {
        r.scalar<std::uint64_t>();
        r.scalar<std::uint64_t>();
        r.text();
        r.text();
        r.bytes(r.scalar<std::uint64_t>(), "the attachment's data within its record");
        const std::size_t covered = r.pos();
        const auto stored = r.scalar<std::uint32_t>();
        const std::size_t start = at.offset + 9;
        check_crc(stored, start, start + covered, "attachment", at);
        break;
      }
      case kMetadata: break;
      default:
        if (at.op < 0x80) r.fail("a data-section record (schema, channel, message, chunk, message index, "
                                 "attachment, metadata, data end), got opcode " + hex_opcode(at.op));
    }
  }

  void schema(Fields& r) {
    McapSchema s;
    s.id = r.scalar<std::uint16_t>();
    s.name = r.text();
    s.encoding = r.text();
    s.data = r.bytes(r.scalar<std::uint32_t>(), "the schema's data within its record");
    if (s.id == 0) return;  // invalid by the spec: ignored
    const auto [it, added] = f_.schemas_.emplace(s.id, s);
    if (!added && (it->second.name != s.name || it->second.data != s.data))
      r.fail("schema " + std::to_string(s.id) + " to repeat as first written, got another (" + s.name + ")");
  }

  void channel(Fields& r) {
    McapChannel c;
    c.id = r.scalar<std::uint16_t>();
    c.schema_id = r.scalar<std::uint16_t>();
    c.topic = r.text();
    c.message_encoding = r.text();
    c.metadata = r.string_map();
    if (c.schema_id != 0 && !f_.schemas_.count(c.schema_id))
      r.fail("a Schema record for schema id " + std::to_string(c.schema_id) + " before channel " + c.topic);
    const auto [it, added] = f_.channels_.emplace(c.id, c);
    if (!added && (it->second.topic != c.topic || it->second.schema_id != c.schema_id))
      r.fail("channel " + std::to_string(c.id) + " to repeat as first written (" + it->second.topic + "), got " +
             c.topic);
  }

  void message(Fields& r, const Place& at) {
    McapMessage m;
    m.channel = r.scalar<std::uint16_t>();
    m.sequence = r.scalar<std::uint32_t>();
    m.log_time = r.scalar<std::uint64_t>();
    m.publish_time = r.scalar<std::uint64_t>();
    const auto channel = f_.channels_.find(m.channel);
    if (channel == f_.channels_.end())
      r.fail("a Channel record for channel id " + std::to_string(m.channel) + " before its messages");
    if (left_in_file(channel->second)) {
      // Where the data starts: after the record's opcode, length and 22 bytes of fields.
      m.in_file = true;
      m.place = {at.in_chunk ? at.chunk : 0, at.offset + 9 + r.pos(), r.remaining()};
    } else {
      m.data = r.rest();
    }
    if (at.in_chunk) chunk_messages_.push_back({at.offset, m.channel, m.log_time});
    f_.messages_.push_back(std::move(m));
  }

  void chunk(Fields& r, const Place& at) {
    r.scalar<std::uint64_t>();  // message start and end time: the messages carry their own
    r.scalar<std::uint64_t>();
    const auto size = r.scalar<std::uint64_t>();
    const auto crc = r.scalar<std::uint32_t>();
    const std::string compression = r.text();
    const std::string records = r.bytes(r.scalar<std::uint64_t>(), "the chunk's records within its record");
    const std::string where = at.str();
    std::string plain;
    if (compression.empty()) {
      if (records.size() != size)
        r.fail("an uncompressed chunk of " + std::to_string(size) + " bytes as its header says, got " +
               std::to_string(records.size()));
      plain = records;
      ++f_.chunks_.uncompressed;
    } else if (compression == "zstd") {
      plain = decompress_zstd(records, static_cast<std::size_t>(size), f_.name_, where);
      ++f_.chunks_.zstd;
    } else if (compression == "lz4") {
      plain = decompress_lz4(records, static_cast<std::size_t>(size), f_.name_, where);
      ++f_.chunks_.lz4;
    } else {
      r.fail("chunk compression '' (none), 'zstd' or 'lz4', got '" + compression + "'");
    }
    if (crc != 0 && crc32(plain.data(), plain.size()) != crc)
      r.fail("the chunk's records to match its uncompressed CRC32 (the chunk is corrupt)");
    chunk_offsets_.push_back(at.offset);
    chunk_messages_.clear();
    std::size_t pos = 0;
    while (pos < plain.size()) {
      if (plain.size() - pos < 9) r.fail("a record at offset " + std::to_string(pos) + " of the chunk's records");
      Place inner{static_cast<std::uint8_t>(plain[pos]), pos, at.offset, true};
      std::uint64_t len;
      std::memcpy(&len, plain.data() + pos + 1, 8);
      if (len > plain.size() - pos - 9)
        throw world::InputError(f_.name_, 0, inner.str(), "expected a record within the chunk's records");
      Fields rec(plain.data() + pos + 9, static_cast<std::size_t>(len), f_.name_, inner);
      pos += 9 + static_cast<std::size_t>(len);
      if (inner.op == kSchema) schema(rec);
      else if (inner.op == kChannel) channel(rec);
      else if (inner.op == kMessage) message(rec, inner);
      // Other records in a chunk: allowed by the spec for later versions and private use; skipped.
    }
  }

  // A Message Index after a chunk: each entry must name a message of that
  // channel at that offset and log time in the chunk just read.
  void message_index(Fields& r) {
    const auto channel = r.scalar<std::uint16_t>();
    Fields entries = r.sub(r.scalar<std::uint32_t>(), "the index's entries within its record");
    while (!entries.done()) {
      const auto time = entries.scalar<std::uint64_t>();
      const auto offset = entries.scalar<std::uint64_t>();
      const auto it = std::lower_bound(chunk_messages_.begin(), chunk_messages_.end(), offset,
                                       [](const ChunkMessage& m, std::uint64_t o) { return m.offset < o; });
      if (it == chunk_messages_.end() || it->offset != offset || it->channel != channel || it->log_time != time)
        r.fail("an index entry naming a message of channel " + std::to_string(channel) + " in the chunk before it, at "
               "offset " + std::to_string(offset) + " (the index does not match the chunk)");
    }
  }

  void summary(std::size_t pos) {
    const std::size_t summary_at = pos;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_index;  // offset, length
    std::optional<std::uint64_t> message_count;
    std::map<std::uint16_t, std::uint64_t> channel_counts;
    while (true) {
      const Place at{next_op(pos), pos};
      const auto [body, size] = record_at(pos, at);
      Fields r(body, size, f_.name_, at);
      if (at.op == kFooter) {
        const auto summary_start = r.scalar<std::uint64_t>();
        r.scalar<std::uint64_t>();
        const auto crc = r.scalar<std::uint32_t>();
        if (b_.size() - pos != kMagicSize || b_.compare(pos, kMagicSize, kMagic, kMagicSize) != 0)
          r.fail("the closing magic \\x89MCAP0\\r\\n right after the footer, at the end of the file");
        if (summary_start != 0) {
          if (summary_start != summary_at)
            r.fail("summary_start " + std::to_string(summary_at) + " (just after Data End), got " +
                   std::to_string(summary_start));
          check_crc(crc, summary_at, at.offset + 25, "summary", at);
          f_.has_summary_ = true;
        }
        break;
      }
      if (at.op == kSchema) schema(r);
      else if (at.op == kChannel) channel(r);
      else if (at.op == kChunkIndex) {
        r.scalar<std::uint64_t>();
        r.scalar<std::uint64_t>();
        const auto offset = r.scalar<std::uint64_t>();
        chunk_index.emplace_back(offset, r.scalar<std::uint64_t>());
      } else if (at.op == kStatistics) {
        message_count = r.scalar<std::uint64_t>();
        r.bytes(2 + 4 * 4 + 8 * 2, "the statistics' counts");
        Fields counts = r.sub(r.scalar<std::uint32_t>(), "the channel counts within the record");
        while (!counts.done()) {
          const auto id = counts.scalar<std::uint16_t>();
          channel_counts[id] = counts.scalar<std::uint64_t>();
        }
      } else if (at.op == kHeader || at.op == kMessage || at.op == kChunk || at.op == kDataEnd) {
        r.fail("a summary-section record or the footer, got opcode " + hex_opcode(at.op));
      }
    }
    check_summary(chunk_index, message_count, channel_counts);
  }

  void check_summary(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& chunk_index,
                     const std::optional<std::uint64_t>& message_count,
                     const std::map<std::uint16_t, std::uint64_t>& channel_counts) const {
    const auto fail = [&](const std::string& what) {
      throw world::InputError(f_.name_, 0, "summary", "expected " + what + " (the summary does not match the data)");
    };
    if (!chunk_index.empty()) {
      if (chunk_index.size() != chunk_offsets_.size())
        fail(std::to_string(chunk_offsets_.size()) + " chunk indexes, one per chunk, got " +
             std::to_string(chunk_index.size()));
      for (const auto& [offset, length] : chunk_index)
        if (!std::binary_search(chunk_offsets_.begin(), chunk_offsets_.end(), offset))
          fail("a chunk at offset " + std::to_string(offset) + " as a chunk index says");
    }
    if (message_count && *message_count != f_.messages_.size())
      fail(std::to_string(*message_count) + " messages as the statistics say, read " +
           std::to_string(f_.messages_.size()));
    for (const auto& [id, count] : channel_counts) {
      const auto n = std::count_if(f_.messages_.begin(), f_.messages_.end(),
                                   [id = id](const McapMessage& m) { return m.channel == id; });
      if (static_cast<std::uint64_t>(n) != count)
        fail(std::to_string(count) + " messages on channel " + std::to_string(id) + ", read " + std::to_string(n));
    }
  }

  bool left_in_file(const McapChannel& c) {
    if (!options_.leave_in_file) return false;
    const auto it = left_.find(c.id);
    if (it != left_.end()) return it->second;
    return left_[c.id] = options_.leave_in_file(c, f_.schema_of(c));
  }

  struct ChunkMessage {
    std::size_t offset;
    std::uint16_t channel;
    std::uint64_t log_time;
  };
  McapFile& f_;
  std::string_view b_;
  const McapReadOptions& options_;
  std::map<std::uint16_t, bool> left_;
  std::vector<std::size_t> chunk_offsets_;       // in file order, so sorted
  std::vector<ChunkMessage> chunk_messages_;     // of the last chunk, by offset
};

McapFile McapFile::read_bytes(const std::string& bytes, const std::string& name, const McapReadOptions& options) {
  auto b = std::make_shared<Bytes>();
  b->copy = bytes;
  b->view = b->copy;
  McapFile f;
  f.name_ = name;
  f.bytes_ = b;
  McapParser(f, b->view, options).parse();
  return f;
}

McapFile McapFile::read_file(const std::string& path, const McapReadOptions& options) {
  world::check_input_file(path, "an MCAP file");
  auto b = std::make_shared<Bytes>();
  const int fd = open(path.c_str(), O_RDONLY);
  struct stat st {};
  if (fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    void* m = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (m != MAP_FAILED) {
      b->map = m;
      b->map_size = static_cast<std::size_t>(st.st_size);
      b->view = std::string_view(static_cast<const char*>(m), b->map_size);
    }
  }
  if (fd >= 0) close(fd);
  if (!b->map) {  // a pipe, an empty file: read (and fail) as before
    b->copy = world::read_input_file(path, "an MCAP file");
    b->view = b->copy;
  }
  McapFile f;
  f.name_ = path;
  f.bytes_ = b;
  McapParser(f, b->view, options).parse();
  return f;
}

std::string McapFile::payload(const McapMessage& m) const {
  if (!m.in_file) return m.data;
  const std::string_view file = bytes_->view;
  if (m.place.chunk == 0) return std::string(file.substr(m.place.offset, m.place.size));
  if (cached_chunk_ != m.place.chunk) {
    // The chunk record as the first read found it (its CRC checked then).
    const Place at{kChunk, static_cast<std::size_t>(m.place.chunk)};
    std::uint64_t len = 0;
    std::memcpy(&len, file.data() + m.place.chunk + 1, 8);
    Fields r(file.data() + m.place.chunk + 9, static_cast<std::size_t>(len), name_, at);
    r.scalar<std::uint64_t>();
    r.scalar<std::uint64_t>();
    const auto size = r.scalar<std::uint64_t>();
    r.scalar<std::uint32_t>();
    const std::string compression = r.text();
    const std::string records = r.bytes(r.scalar<std::uint64_t>(), "the chunk's records within its record");
    if (compression == "zstd") cached_records_ = decompress_zstd(records, static_cast<std::size_t>(size), name_, at.str());
    else if (compression == "lz4") cached_records_ = decompress_lz4(records, static_cast<std::size_t>(size), name_, at.str());
    else cached_records_ = records;
    cached_chunk_ = m.place.chunk;
  }
  return cached_records_.substr(static_cast<std::size_t>(m.place.offset), static_cast<std::size_t>(m.place.size));
}

const McapSchema* McapFile::schema_of(const McapChannel& channel) const {
  const auto it = schemas_.find(channel.schema_id);
  return it == schemas_.end() ? nullptr : &it->second;
}

}  // namespace sim
