// Issue 7's 20-seed accuracy requirements, on the office driver with the
// default configuration (20 000 particles at most).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "filter_runs.h"

namespace localization_test {
namespace {

TEST(FilterSlow, GlobalLocalizationConvergesWithin15sIn19Of20Seeds) {
  int converged = 0;
  std::string missed;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RunOptions o;
    o.global = true;
    o.duration = 30.0;  // converged at 15 s and staying so until 30 s
    const std::optional<double> since = converged_since(run_office(localization::MclConfig{}, seed, o), 0.3, 0.0);
    if (since && *since <= 15.0)
      ++converged;
    else
      missed += " " + std::to_string(seed);
  }
  std::printf("[ figures  ] converged within 15 s in %d of seeds 0-19; missed:%s\n", converged, missed.c_str());
  EXPECT_GE(converged, 19) << "seeds not converged within 15 s:" << missed;
}

TEST(FilterSlow, KidnapRecoveredWithin30sIn16Of20Seeds) {
  int recovered = 0;
  std::string missed;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RunOptions o;
    o.duration = 60.0;
    o.kidnap_time = 10.0;
    o.kidnap_waypoint = 8;  // from the first room to the corridor, 3.5 m east
    const std::optional<double> since = converged_since(run_office(localization::MclConfig{}, seed, o), 0.3, 10.0);
    if (since && *since <= 40.0)
      ++recovered;
    else
      missed += " " + std::to_string(seed);
  }
  std::printf("[ figures  ] recovered within 30 s in %d of seeds 0-19; missed:%s\n", recovered, missed.c_str());
  EXPECT_GE(recovered, 16) << "seeds not recovered within 30 s:" << missed;
}

TEST(FilterSlow, BeamModelTrackingWithin5cmAnd1Degree) {
  localization::MclConfig c;
  c.laser_model = "beam";
  c.threads = 2;  // also builds the expected-range table on 2 threads
  RunOptions o;
  o.duration = 30.0;
  const RunRecord r = run_office(c, 1, o);
  double sum_position = 0.0, sum_heading = 0.0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    sum_position += r.position_error[i] * r.position_error[i];
    sum_heading += r.heading_error[i] * r.heading_error[i];
  }
  const double n = static_cast<double>(r.time.size());
  EXPECT_LE(std::sqrt(sum_position / n), 0.05);
  EXPECT_LE(std::sqrt(sum_heading / n), M_PI / 180.0);
}

}  // namespace
}  // namespace localization_test
