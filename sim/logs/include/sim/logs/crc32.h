#pragma once
// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320: zlib's crc32), the
// checksum MCAP puts on chunks, the data section and the summary (public
// for the tests' handmade files).

#include <cstddef>
#include <cstdint>

namespace sim {

// The CRC of [data, data+size) continued from `crc` (0 to start).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace sim
