#pragma once
// What the fuzz targets share: the readers take files, so each input is
// written to a scratch folder private to the process (named per target),
// read back by the reader under test, and removed with the folder at exit.
// A target returns normally for a result or a world::InputError; anything
// else (a crash, a sanitizer report, another exception) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fuzz {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("dsmcl_fuzz_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  // Writes `bytes` to <dir>/<file> and returns the path.
  std::string write(const std::string& file, const std::string& bytes) const {
    const std::string path = (dir_ / file).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

 private:
  std::filesystem::path dir_;
};

inline std::string bytes_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace fuzz

// Each target is one function, fuzz_<name>; the libFuzzer build (DSMCL_FUZZ)
// also gives it the entry point libFuzzer calls, the normal build runs it on
// the committed corpus and regressions (corpus_test.cpp).
#ifdef DSMCL_LIBFUZZER
#define DSMCL_FUZZ_ENTRY(fn) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return fn(data, size); }
#else
#define DSMCL_FUZZ_ENTRY(fn)
#endif
