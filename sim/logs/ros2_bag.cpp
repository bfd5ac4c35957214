#include "sim/logs/ros2_bag.h"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "world/input_error.h"
#include "world/input_file.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

std::string extension(const std::string& path) { return fs::path(path).extension().string(); }

// One prepared statement, finalized however the reading ends.
struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

struct Database {
  sqlite3* db = nullptr;
  ~Database() { sqlite3_close(db); }
};

}  // namespace

bool Ros2Bag::is_ros2_bag(const std::string& path) {
  const std::string ext = extension(path);
  return ext == ".mcap" || ext == ".db3" || (fs::is_directory(path) && fs::is_regular_file(fs::path(path) / "metadata.yaml"));
}

Ros2Bag Ros2Bag::open(const std::string& path, std::function<bool(const std::string& type)> leave_in_file) {
  Ros2Bag bag;
  if (fs::is_directory(path)) {
    const std::string meta = (fs::path(path) / "metadata.yaml").string();
    world::check_input_file(meta, "a rosbag2 folder's metadata.yaml");
    const world::YamlNode root = world::YamlNode::load_file(meta);
    const world::YamlNode info = root["rosbag2_bagfile_information"];
    bag.storage_ = info["storage_identifier"].as_string();
    if (bag.storage_ != "mcap" && bag.storage_ != "sqlite3")
      info["storage_identifier"].fail("expected mcap or sqlite3, got '" + bag.storage_ + "'");
    const world::YamlNode files = info["relative_file_paths"];
    files.expect_sequence();
    if (files.size() == 0) files.fail("expected at least one bag file");
    for (const world::YamlNode& f : files.elements()) {
      const std::string file = (fs::path(path) / f.as_string()).string();
      try {
        world::check_input_file(file, bag.storage_ == "mcap" ? "an MCAP file" : "an SQLite3 bag file");
      } catch (const world::InputError& e) {
        f.fail(e.what());
      }
      bag.storage_ == "mcap" ? bag.add_mcap(file, leave_in_file) : bag.add_sqlite(file);
    }
  } else if (extension(path) == ".db3") {
    world::check_input_file(path, "an SQLite3 bag file (.db3)");
    bag.storage_ = "sqlite3";
    bag.add_sqlite(path);
  } else {
    bag.storage_ = "mcap";
    bag.add_mcap(path, leave_in_file);
  }
  // Files are in order and each file's messages are; a split bag's files
  // may still overlap in time.
  std::stable_sort(bag.messages_.begin(), bag.messages_.end(),
                   [](const Ros2Message& a, const Ros2Message& b) { return a.log_time < b.log_time; });
  return bag;
}

std::size_t Ros2Bag::topic_index(const Ros2Topic& t, const std::string& file) {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].name != t.name) continue;
    if (topics_[i].type != t.type)
      throw world::InputError(file, 0, t.name,
                              "the type " + topics_[i].type + " this topic has in the bag's other files, got " + t.type);
    return i;
  }
  topics_.push_back(t);
  return topics_.size() - 1;
}

void Ros2Bag::add_mcap(const std::string& file, const std::function<bool(const std::string&)>& leave_in_file) {
  McapReadOptions options;
  if (leave_in_file)
    options.leave_in_file = [&leave_in_file](const McapChannel&, const McapSchema* schema) {
      return schema && leave_in_file(schema->name);
    };
  auto shared = std::make_shared<McapFile>(McapFile::read_file(file, options));
  McapFile& mcap = *shared;
  files_.push_back(file);
  chunks_.uncompressed += mcap.chunks().uncompressed;
  chunks_.zstd += mcap.chunks().zstd;
  chunks_.lz4 += mcap.chunks().lz4;
  std::map<std::uint16_t, std::size_t> index;
  for (const auto& [id, c] : mcap.channels()) {
    const McapSchema* schema = mcap.schema_of(c);
    index[id] = topic_index({c.topic, schema ? schema->name : "", c.message_encoding}, file);
  }
  std::vector<McapMessage> messages = mcap.release_messages();
  messages_.reserve(messages_.size() + messages.size());
  bool kept = false;
  for (McapMessage& m : messages) {
    Ros2Message r{index.at(m.channel), m.log_time, std::move(m.data), mcaps_.size(), std::nullopt};
    if (m.in_file) {
      r.in_file = std::move(m);
      kept = true;
    }
    messages_.push_back(std::move(r));
  }
  if (kept) mcaps_.push_back(std::move(shared));
}

std::string Ros2Bag::payload(const Ros2Message& m) const {
  return m.in_file ? mcaps_.at(m.mcap)->payload(*m.in_file) : m.data;
}

void Ros2Bag::add_sqlite(const std::string& file) {
  files_.push_back(file);
  Database db;
  const auto fail = [&](const std::string& where, const std::string& expected) {
    throw world::InputError(file, 0, where, "expected " + expected + " (" + sqlite3_errmsg(db.db) + ")");
  };
  if (sqlite3_open_v2(file.c_str(), &db.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    fail("", "an SQLite3 database");
  std::map<std::int64_t, std::size_t> index;
  {
    Statement st;
    if (sqlite3_prepare_v2(db.db, "SELECT id, name, type, serialization_format FROM topics", -1, &st.s, nullptr) !=
        SQLITE_OK) {
      // SQLite reads the file only now: another file fails here.
      if (sqlite3_errcode(db.db) == SQLITE_NOTADB) fail("", "an SQLite3 database (a rosbag2 .db3)");
      fail("topics", "a rosbag2 SQLite3 file with a table topics(id, name, type, serialization_format)");
    }
    int rc;
    while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
      const auto text = [&](int col) {
        const unsigned char* t = sqlite3_column_text(st.s, col);
        return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
      };
      index[sqlite3_column_int64(st.s, 0)] = topic_index({text(1), text(2), text(3)}, file);
    }
    if (rc != SQLITE_DONE) fail("topics", "the table topics to read through");
  }
  Statement st;
  if (sqlite3_prepare_v2(db.db, "SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id", -1, &st.s,
                         nullptr) != SQLITE_OK)
    fail("messages", "a rosbag2 SQLite3 file with a table messages(id, topic_id, timestamp, data)");
  int rc;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    const std::int64_t topic = sqlite3_column_int64(st.s, 0);
    const auto it = index.find(topic);
    if (it == index.end())
      throw world::InputError(file, 0, "messages",
                              "expected messages of the topics table's topics, got topic_id " + std::to_string(topic));
    const std::int64_t stamp = sqlite3_column_int64(st.s, 1);
    if (stamp < 0)
      throw world::InputError(file, 0, "messages", "expected timestamps of 0 or more, got " + std::to_string(stamp));
    const void* blob = sqlite3_column_blob(st.s, 2);
    const int n = sqlite3_column_bytes(st.s, 2);
    messages_.push_back({it->second, static_cast<std::uint64_t>(stamp),
                         blob ? std::string(static_cast<const char*>(blob), static_cast<std::size_t>(n)) : ""});
  }
  if (rc != SQLITE_DONE) fail("messages", "the table messages to read through");
}

}  // namespace sim
