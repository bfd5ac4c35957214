// write_test_bag KIND OUT: writes one of bag_writer.h's handmade bags for the
// dsmcl command's checks (tests/tools/bad_input_test.sh), which cannot make a
// binary bag from bash. KIND:
//   backwards  3000 stamps 0.1 s apart from 1000 s, the clock set back
//              5 minutes after the first 1000 (as the CARMEN case)
//   stalled    1000 stamps 0.1 s apart, then 2000 at one stamp (a clock that
//              stopped for what was minutes of driving)
//   jump       1000 stamps 0.1 s apart, then the clock 10^6 s ahead

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bag_writer.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_test_bag backwards|stalled|jump OUT\n");
    return 2;
  }
  const std::string kind = argv[1];
  std::vector<double> stamps;
  for (int i = 0; i < 3000; ++i) {
    const double t = 1000.0 + 0.1 * i;
    if (kind == "backwards") stamps.push_back(i < 1000 ? t : t - 300.0);
    else if (kind == "stalled") stamps.push_back(i < 1000 ? t : 1100.0);
    else if (kind == "jump") stamps.push_back(i < 1000 ? t : t + 1e6);
    else {
      std::fprintf(stderr, "write_test_bag: unknown kind '%s'\n", argv[1]);
      return 2;
    }
  }
  std::ofstream out(argv[2], std::ios::binary);
  out << bag_test::drive_bag(stamps);
  return out ? 0 : 1;
}
