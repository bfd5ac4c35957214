#pragma once
// Fixed-point decimal text of a double, the characters printf("%.<n>f")
// writes (both round the exact binary value to nearest, ties to even), at a
// fraction of its cost: a run writes some 30 000 numbers into metrics.csv
// and the trajectories, and snprintf was 2% of office_tracking's wall time.

#include <string>

namespace world {

// Appends `value` with `decimals` digits after the point (0 to 17); a NaN
// or an infinity appends nothing (an empty CSV field).
void append_fixed(std::string& out, double value, int decimals);

}  // namespace world
