#include "sim/logs/ros_bag.h"

#include <cstring>

#include "world/input_error.h"
#include "world/input_file.h"

namespace sim {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpMessage = 0x02, kOpBagHeader = 0x03, kOpIndex = 0x04, kOpChunk = 0x05,
                       kOpChunkInfo = 0x06, kOpConnection = 0x07;

std::uint32_t le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // bags are little-endian, as is every machine we build for
  return v;
}

std::string at_byte(std::size_t offset) { return "byte " + std::to_string(offset); }

// "name=value" fields of a record header (or of a connection record's data).
using HeaderFields = std::map<std::string, std::string>;

}  // namespace

class RosBagParser {
 public:
  RosBagParser(RosBag& bag) : bag_(bag) {}

  // Records in [data, data+size); `base` is their file offset (for messages),
  // `in_chunk` whether they come from a chunk (which holds only messages and connections).
  void parse(const char* data, std::size_t size, std::size_t base, bool in_chunk) {
    std::size_t pos = 0;
    while (pos < size) {
      const std::size_t record_at = base + pos;
      const std::string header = take(data, size, pos, base, "a record header length");
      const HeaderFields fields = parse_fields(header, record_at);
      const std::string body = take(data, size, pos, base, "a record data length");
      const std::string& op = field(fields, "op", record_at);
      if (op.size() != 1) fail(record_at, "a 1-byte 'op' field");
      const auto code = static_cast<std::uint8_t>(op[0]);
      if (in_chunk && code != kOpMessage && code != kOpConnection)
        fail(record_at, "only message and connection records inside a chunk");
      switch (code) {
        case kOpMessage: read_message(fields, body, record_at); break;
        case kOpConnection: read_connection(fields, body, record_at); break;
        case kOpChunk: read_chunk(fields, body, record_at + 8 + header.size()); break;
        case kOpBagHeader:
        case kOpIndex:
        case kOpChunkInfo: break;  // the index: not needed to read in file order
        default: fail(record_at, "a record op 0x02-0x07, got " + std::to_string(code));
      }
    }
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& expected) const {
    throw world::InputError(bag_.name_, 0, at_byte(offset), "expected " + expected);
  }

  // A length-prefixed block at pos, advancing pos past it.
  std::string take(const char* data, std::size_t size, std::size_t& pos, std::size_t base, const char* what) {
    if (size - pos < 4) fail(base + pos, std::string(what) + " (the bag is truncated)");
    const std::uint32_t len = le32(data + pos);
    if (size - pos - 4 < len)
      fail(base + pos, std::to_string(len) + " more bytes after " + what + ", only " +
                           std::to_string(size - pos - 4) + " left (the bag is truncated)");
    std::string out(data + pos + 4, len);
    pos += 4 + len;
    return out;
  }

  HeaderFields parse_fields(const std::string& h, std::size_t offset) const {
    HeaderFields fields;
    std::size_t pos = 0;
    while (pos < h.size()) {
      if (h.size() - pos < 4) fail(offset, "a header field length");
      const std::uint32_t len = le32(h.data() + pos);
      if (h.size() - pos - 4 < len) fail(offset, "a header field within its header");
      const std::string f = h.substr(pos + 4, len);
      const std::size_t eq = f.find('=');
      if (eq == std::string::npos || eq == 0) fail(offset, "header fields written name=value");
      fields[f.substr(0, eq)] = f.substr(eq + 1);
      pos += 4 + len;
    }
    return fields;
  }

  const std::string& field(const HeaderFields& f, const std::string& name, std::size_t offset) const {
    const auto it = f.find(name);
    if (it == f.end()) fail(offset, "a '" + name + "' field in the record header");
    return it->second;
  }

  std::uint32_t field_u32(const HeaderFields& f, const std::string& name, std::size_t offset) const {
    const std::string& v = field(f, name, offset);
    if (v.size() != 4) fail(offset, "a 4-byte '" + name + "' field");
    return le32(v.data());
  }

  void read_connection(const HeaderFields& fields, const std::string& body, std::size_t offset) {
    RosBagConnection c;
    c.id = field_u32(fields, "conn", offset);
    c.topic = field(fields, "topic", offset);
    const HeaderFields info = parse_fields(body, offset);
    c.type = field(info, "type", offset);
    c.md5sum = field(info, "md5sum", offset);
    if (auto it = info.find("callerid"); it != info.end()) c.callerid = it->second;
    bag_.connections_.emplace(c.id, std::move(c));  // repeated after the chunks: the first one stays
  }

  void read_message(const HeaderFields& fields, const std::string& body, std::size_t offset) {
    RosBagMessage m;
    m.connection = field_u32(fields, "conn", offset);
    const std::string& time = field(fields, "time", offset);
    if (time.size() != 8) fail(offset, "an 8-byte 'time' field");
    m.record_time = le32(time.data()) + 1e-9 * le32(time.data() + 4);
    m.data = body;
    bag_.messages_.push_back(std::move(m));
  }

  void read_chunk(const HeaderFields& fields, const std::string& body, std::size_t data_offset) {
    const std::string& compression = field(fields, "compression", data_offset);
    const std::uint32_t size = field_u32(fields, "size", data_offset);
    const std::string where = "chunk at " + at_byte(data_offset);
    std::string plain;
    if (compression == "none") {
      if (body.size() != size) fail(data_offset, "a chunk of " + std::to_string(size) + " bytes as its header says");
      plain = body;
      ++bag_.chunks_.uncompressed;
    } else if (compression == "bz2") {
      plain = decompress_bz2(body, size, bag_.name_, where);
      ++bag_.chunks_.bz2;
    } else if (compression == "lz4") {
      plain = decompress_lz4(body, size, bag_.name_, where);
      ++bag_.chunks_.lz4;
    } else {
      fail(data_offset, "chunk compression none, bz2 or lz4, got '" + compression + "'");
    }
    parse(plain.data(), plain.size(), data_offset, true);
  }

  RosBag& bag_;
};

RosBag RosBag::read_bytes(const std::string& bytes, const std::string& name) {
  RosBag bag;
  bag.name_ = name;
  const std::size_t magic = sizeof(kMagic) - 1;
  if (bytes.compare(0, magic, kMagic) != 0) {
    const bool other_version = bytes.compare(0, 9, "#ROSBAG V") == 0;
    throw world::InputError(name, 0, "", other_version ? "expected ROS bag format 2.0, got '" +
                                                             bytes.substr(0, bytes.find('\n')) + "'"
                                                       : "expected a ROS bag (a file starting '#ROSBAG V2.0')");
  }
  RosBagParser(bag).parse(bytes.data() + magic, bytes.size() - magic, magic, false);
  return bag;
}

RosBag RosBag::read_file(const std::string& path) {
  return read_bytes(world::read_input_file(path, "a ROS bag file"), path);
}

const RosBagConnection& RosBag::connection_of(const RosBagMessage& message) const {
  const auto it = connections_.find(message.connection);
  if (it == connections_.end())
    throw world::InputError(name_, 0, "conn", "a connection record for id " + std::to_string(message.connection));
  return it->second;
}

}  // namespace sim
