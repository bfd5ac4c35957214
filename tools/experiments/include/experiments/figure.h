#pragma once
// The Fig. 7 figure of merged runs, drawn with PLplot's cairo driver: each
// curve's mean as a line over its shaded 95% band, a legend, a grid, axis
// labels with units. PNG or PDF by the file's extension.

#include <string>
#include <vector>

#include "experiments/aggregate.h"

namespace experiments {

struct FigureOptions {
  std::string out_file;  // .png (pngcairo) or .pdf (pdfcairo)
  std::string x_label = "time (s)";
  std::string y_label;
  std::string title;     // above the plot; may be empty
  bool log_y = false;    // logarithmic y axis (values <= 0 are left out)
};

// Throws world::InputError (file "--out") for another extension, and
// std::runtime_error when PLplot lacks the cairo device or the file cannot
// be written. Writes to a temporary name in the same folder and renames it
// into place, so a reader never sees half a figure.
void draw_figure(const std::vector<Curve>& curves, const FigureOptions& options);

}  // namespace experiments
