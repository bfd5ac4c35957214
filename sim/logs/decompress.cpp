#include "sim/logs/decompress.h"

#include <bzlib.h>
#include <lz4frame.h>
#include <zstd.h>

#include "world/input_error.h"

namespace sim {
namespace {

// A corrupt size field must not allocate gigabytes: rosbag writes chunks of
// about 768 KB, and neither codec gets near 1000:1 on sensor data (MCAP writers chunk a few MB).
void check_plausible_size(std::size_t compressed, std::size_t expected, const std::string& file,
                          const std::string& where) {
  if (expected > (std::size_t{1} << 30) || expected > 1000 * compressed + 4096)
    throw world::InputError(file, 0, where,
                            "a plausible uncompressed size, got " + std::to_string(expected) + " bytes from " +
                                std::to_string(compressed) + " compressed");
}

}  // namespace

std::string decompress_bz2(const std::string& compressed, std::size_t expected_size, const std::string& file,
                           const std::string& where) {
  check_plausible_size(compressed.size(), expected_size, file, where);
  std::string out(expected_size, '\0');
  unsigned int out_len = static_cast<unsigned int>(expected_size);
  // libbz2 takes non-const pointers but does not write through the source.
  const int rc = BZ2_bzBuffToBuffDecompress(out.data(), &out_len, const_cast<char*>(compressed.data()),
                                            static_cast<unsigned int>(compressed.size()), 0, 0);
  if (rc != BZ_OK || out_len != expected_size)
    throw world::InputError(file, 0, where,
                            "a bz2 chunk of " + std::to_string(expected_size) + " bytes (bzlib error " +
                                std::to_string(rc) + ", " + std::to_string(out_len) + " bytes)");
  return out;
}

std::string decompress_lz4(const std::string& compressed, std::size_t expected_size, const std::string& file,
                           const std::string& where) {
  check_plausible_size(compressed.size(), expected_size, file, where);
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
    throw world::InputError(file, 0, where, "an lz4 decompression context (out of memory?)");
  std::string out(expected_size, '\0');
  std::size_t in_pos = 0, out_pos = 0;
  std::size_t hint = 1;
  std::string error;
  while (hint != 0 && error.empty()) {
    std::size_t in_size = compressed.size() - in_pos;
    std::size_t out_size = expected_size - out_pos;
    if (in_size == 0) {
      error = "the frame ends early";
      break;
    }
    hint = LZ4F_decompress(ctx, out.data() + out_pos, &out_size, compressed.data() + in_pos, &in_size, nullptr);
    if (LZ4F_isError(hint)) error = LZ4F_getErrorName(hint);
    in_pos += in_size;
    out_pos += out_size;
    // No progress with input left: the output is full, the frame holds more than the header says.
    if (error.empty() && hint != 0 && in_size == 0 && out_size == 0) error = "more data than the chunk header says";
  }
  LZ4F_freeDecompressionContext(ctx);
  if (error.empty() && out_pos != expected_size) error = std::to_string(out_pos) + " bytes";
  if (!error.empty())
    throw world::InputError(file, 0, where, "an lz4 frame of " + std::to_string(expected_size) + " bytes (" + error + ")");
  return out;
}


std::string decompress_zstd(const std::string& compressed, std::size_t expected_size, const std::string& file,
                            const std::string& where) {
  check_plausible_size(compressed.size(), expected_size, file, where);
  std::string out(expected_size, '\0');
  const std::size_t got = ZSTD_decompress(out.data(), out.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(got) || got != expected_size)
    throw world::InputError(file, 0, where,
                            "a zstd chunk of " + std::to_string(expected_size) + " bytes (" +
                                (ZSTD_isError(got) ? std::string(ZSTD_getErrorName(got))
                                                   : std::to_string(got) + " bytes") +
                                ")");
  return out;
}

}  // namespace sim
