#pragma once
// What an MCAP file holds, from its summary section and message indexes
// alone (`dsmcl replay --list` on a bag of many gigabytes): the footer, the
// summary (its CRC checked), then each chunk's message index records, read
// at the offsets the chunk indexes give; no chunk is decompressed. The
// counts and log times are those of the messages themselves (the indexes
// list every one), so the listing equals a full read's.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sim {

struct McapTopicSummary {
  std::uint16_t channel = 0;
  std::string topic, type, message_encoding;
  std::uint64_t count = 0;
  std::uint64_t first_time = 0, last_time = 0;  // log times, nanoseconds (when count > 0)
};

// Channels in id order. nullopt when the file cannot be listed this way (no
// summary, no chunk indexes, a chunk without message indexes, messages
// outside chunks): then read it whole. Throws world::InputError for a
// damaged footer, summary or index, naming the file and the offset.
std::optional<std::vector<McapTopicSummary>> read_mcap_summary(const std::string& path);

}  // namespace sim
