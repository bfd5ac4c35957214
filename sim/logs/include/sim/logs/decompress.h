#pragma once
// Chunk decompression for the bag readers (ROS 1: bz2, lz4; MCAP: zstd,
// lz4). `expected_size` is the chunk header's uncompressed size: a
// different result, or an implausible size (a corrupt field must not
// allocate gigabytes), is a world::InputError naming `file` and `where`
// (the chunk).

#include <cstddef>
#include <string>

namespace sim {

std::string decompress_bz2(const std::string& compressed, std::size_t expected_size, const std::string& file,
                           const std::string& where);
// LZ4 frame format (what rosbag's roslz4 and MCAP writers write).
std::string decompress_lz4(const std::string& compressed, std::size_t expected_size, const std::string& file,
                           const std::string& where);
// One or more zstd frames (MCAP's "zstd").
std::string decompress_zstd(const std::string& compressed, std::size_t expected_size, const std::string& file,
                            const std::string& where);

}  // namespace sim
