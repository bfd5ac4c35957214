#include "localization/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>

namespace localization {
namespace {

TEST(ThreadPool, ChunksCoverTheRangeOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      for (int repeat = 0; repeat < 3; ++repeat)
        pool.parallel_for(n, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) ++hits[i];
        });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 3) << "n " << n << " i " << i;
    }
  }
}

}  // namespace
}  // namespace localization
