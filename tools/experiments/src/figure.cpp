#include "experiments/figure.h"

#include <plplot/plstream.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>

#include "world/input_error.h"

namespace fs = std::filesystem;

namespace experiments {
namespace {

// Okabe & Ito's colour-blind-safe palette (without its yellow, too pale on
// white), then black; beyond it the colours repeat with dashed lines.
constexpr std::array<std::array<int, 3>, 7> kPalette = {{
    {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}, {0, 0, 0},
}};
constexpr int kBackground = 0, kInk = 1, kGrid = 2, kFirstLine = 3;
constexpr int kFirstBand = kFirstLine + static_cast<int>(kPalette.size());

bool device_available(const char* name) {
  // plgDevs fills arrays the caller allocates; *n says their size on the way in.
  std::array<const char*, 128> menu_store{}, device_store{};
  const char** menu = menu_store.data();
  const char** devices = device_store.data();
  int n = static_cast<int>(device_store.size());
  plgDevs(&menu, &devices, &n);
  bool found = false;
  for (int i = 0; i < n; ++i) found = found || std::string(devices[i]) == name;
  return found;
}

double plotted(double v, bool log_y) {
  if (!std::isfinite(v)) return NAN;
  if (!log_y) return v;
  return v > 0 ? std::log10(v) : NAN;
}

// Runs of consecutive finite points (a band is drawn where 2 or more runs cover t).
template <typename F>
void for_each_finite_run(std::size_t n, const F& finite, const std::function<void(std::size_t, std::size_t)>& body) {
  std::size_t i = 0;
  while (i < n) {
    while (i < n && !finite(i)) ++i;
    std::size_t j = i;
    while (j < n && finite(j)) ++j;
    if (j > i) body(i, j);
    i = j;
  }
}

std::string tick_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return b;
}

// A step of 1, 2 or 5 times a power of ten giving 4 to 10 ticks over `range`.
double nice_step(double range) {
  const double raw = range / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw))), norm = raw / mag;
  return (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
}

// The labels of the ticks at multiples of `step` in [lo, hi] (log: the decades, lo and hi in log10).
std::vector<std::string> tick_labels(double lo, double hi, double step, bool log_axis) {
  std::vector<std::string> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
    out.push_back(tick_text(log_axis ? std::pow(10.0, k * step) : k * step));
  if (out.empty()) out.push_back(tick_text(lo));
  return out;
}

// Tick labels as plain numbers ("0.02", "12000", "0.001"): PLplot's own move
// a common factor into a "(x10^-2)" note at the axis end, which a reader
// misses and which collides with the title.
void tick_label(PLINT axis, PLFLT value, char* out, PLINT size, PLPointer data) {
  const bool log_axis = axis == PL_Y_AXIS && *static_cast<const bool*>(data);
  std::snprintf(out, static_cast<std::size_t>(size), "%s", tick_text(log_axis ? std::pow(10.0, value) : value).c_str());
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

}  // namespace

void draw_figure(const std::vector<Curve>& curves, const FigureOptions& o) {
  const std::string ext = fs::path(o.out_file).extension().string();
  const bool pdf = ext == ".pdf";
  if (ext != ".png" && !pdf) throw world::InputError("--out", 0, "", "expected a .png or .pdf file, got '" + o.out_file + "'");
  const char* device = pdf ? "pdfcairo" : "pngcairo";
  if (!device_available(device))
    throw std::runtime_error(std::string("PLplot has no '") + device + "' device (install plplot-driver-cairo)");
  const fs::path parent = fs::absolute(o.out_file).parent_path();
  if (!fs::is_directory(parent)) throw world::InputError("--out", 0, "", "folder " + parent.string() + " does not exist");
  const std::string tmp = (parent / ("." + fs::path(o.out_file).filename().string() + ".tmp." +
                                     std::to_string(::getpid()) + ext)).string();

  // Data ranges, in plotted units (log10 for a log axis).
  Range x, y;
  for (const Curve& c : curves)
    for (std::size_t i = 0; i < c.t.size(); ++i) {
      x.add(c.t[i]);
      y.add(plotted(c.mean[i], o.log_y));
      y.add(plotted(c.high[i], o.log_y));
      // A log axis starts below the lowest mean, not the lowest band: a t
      // band near 0 reaches decades down, and is cut at the axis.
      if (!o.log_y) y.add(plotted(c.low[i], o.log_y));
    }
  if (x.empty()) x = {0.0, 1.0};
  if (y.empty()) y = {0.0, 1.0};
  if (!o.log_y) y.lo = 0.0;  // errors and particle counts: the bands are cut at 0
  if (x.hi <= x.lo) x.hi = x.lo + 1.0;
  if (y.hi <= y.lo) y.hi = y.lo + 1.0;

  {
    auto pls = std::make_unique<plstream>();
    pls->sdev(device);
    pls->sfnam(tmp.c_str());
    // PNG: 1500 x 900 pixels; PDF: 7.5 x 4.5 inches (PLplot's cairo page size is in points there).
    if (pdf) pls->spage(72.0, 72.0, 540, 324, 0, 0);
    else pls->spage(150.0, 150.0, 1500, 900, 0, 0);
    pls->scolbg(255, 255, 255);
    pls->scmap0n(kFirstBand + static_cast<int>(kPalette.size()));
    pls->scol0(kInk, 0, 0, 0);
    pls->scol0(kGrid, 215, 215, 215);
    for (std::size_t i = 0; i < kPalette.size(); ++i) {
      const auto& c = kPalette[i];
      pls->scol0(kFirstLine + static_cast<int>(i), c[0], c[1], c[2]);
      pls->scol0a(kFirstBand + static_cast<int>(i), c[0], c[1], c[2], 0.18);
    }
    pls->init();
    pls->adv(0);
    pls->schr(0.0, 1.0);
    // Margins from what they hold: the y label clears the widest tick
    // label (ticks chosen here, so their text is known), the legend (top
    // right, inside the axes) gets headroom so no curve or band runs under it.
    PLFLT def_ht = 0.0, char_ht = 0.0, sx0, sx1, sy0, sy1;
    pls->gchr(def_ht, char_ht);
    pls->gspa(sx0, sx1, sy0, sy1);
    const double page_w = sx1 - sx0, page_h = sy1 - sy0;  // mm
    const double x_step = nice_step(x.hi - x.lo);
    const double spacing = 1.9, line_len = 0.07;
    std::size_t longest = 0;
    for (const Curve& c : curves) longest = std::max(longest, c.label.size());
    double y_hi = y.lo + (y.hi - y.lo) * 1.05, y_step = 1.0, y_label_disp = 4.0;
    double left = 0.1, right = 0.97, bottom = 4.6 * char_ht / page_h, top = 1.0 - (o.title.empty() ? 1.2 : 3.2) * char_ht / page_h;
    right = 1.0 - (0.8 + 0.5 * static_cast<double>(tick_labels(x.lo, x.hi, x_step, false).back().size())) * char_ht / page_w;
    for (int pass = 0; pass < 2; ++pass) {  // headroom widens the y range, which may widen the labels
      const double lo = o.log_y ? std::floor(y.lo) : y.lo, hi = o.log_y ? std::ceil(y_hi) : y_hi;
      y_step = o.log_y ? 1.0 : nice_step(hi - lo);
      std::size_t widest = 0;
      for (const std::string& l : tick_labels(lo, hi, y_step, o.log_y)) widest = std::max(widest, l.size());
      y_label_disp = 1.6 + 0.95 * static_cast<double>(widest);  // a digit is about 0.9 character heights wide here
      left = (y_label_disp + 1.0) * char_ht / page_w;
      const double plot_w_mm = page_w * (right - left), plot_h_mm = page_h * (top - bottom);
      const double legend_h = (static_cast<double>(curves.size()) * spacing + 1.2) * char_ht / plot_h_mm + 0.03;
      const double legend_w = line_len + (2.0 + 0.85 * static_cast<double>(longest)) * char_ht / plot_w_mm + 0.03;
      Range under;  // the data under the legend's columns
      const double legend_x0 = x.hi - legend_w * (x.hi - x.lo);
      for (const Curve& c : curves)
        for (std::size_t i = 0; i < c.t.size(); ++i)
          if (c.t[i] >= legend_x0) under.add(plotted(c.high[i], o.log_y)), under.add(plotted(c.mean[i], o.log_y));
      y_hi = y.lo + (y.hi - y.lo) * 1.05;
      if (!under.empty() && legend_h < 0.8) y_hi = std::max(y_hi, y.lo + (under.hi - y.lo) / (1.0 - legend_h));
    }
    if (o.log_y) y.lo = std::floor(y.lo), y_hi = std::ceil(y_hi);
    pls->vpor(left, right, bottom, top);
    pls->wind(x.lo, x.hi, y.lo, y_hi);

    // Grid, under everything.
    pls->col0(kGrid);
    pls->width(1.0);
    pls->box("g", x_step, 0, o.log_y ? "gl" : "g", y_step, 0);
    // Bands, then every mean line above every band.
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const Curve& c = curves[k];
      pls->col0(kFirstBand + static_cast<int>(k % kPalette.size()));
      const auto finite = [&](std::size_t i) {
        return std::isfinite(plotted(c.low[i], o.log_y)) && std::isfinite(plotted(c.high[i], o.log_y));
      };
      for_each_finite_run(c.t.size(), finite, [&](std::size_t i, std::size_t j) {
        std::vector<PLFLT> px, py;
        for (std::size_t m = i; m < j; ++m) px.push_back(c.t[m]), py.push_back(std::min(plotted(c.high[m], o.log_y), y_hi));
        for (std::size_t m = j; m-- > i;) px.push_back(c.t[m]), py.push_back(std::max(plotted(c.low[m], o.log_y), y.lo));
        if (px.size() >= 3) pls->fill(static_cast<PLINT>(px.size()), px.data(), py.data());
      });
    }
    std::vector<PLINT> line_colors, line_styles;
    std::vector<PLFLT> line_widths;
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const Curve& c = curves[k];
      line_colors.push_back(kFirstLine + static_cast<int>(k % kPalette.size()));
      line_styles.push_back(1 + static_cast<int>((k / kPalette.size()) % 8));
      line_widths.push_back(pdf ? 1.5 : 3.0);
      pls->col0(line_colors.back());
      pls->lsty(line_styles.back());
      pls->width(line_widths.back());
      const auto finite = [&](std::size_t i) { return std::isfinite(plotted(c.mean[i], o.log_y)); };
      for_each_finite_run(c.t.size(), finite, [&](std::size_t i, std::size_t j) {
        std::vector<PLFLT> px(c.t.begin() + static_cast<long>(i), c.t.begin() + static_cast<long>(j)), py;
        for (std::size_t m = i; m < j; ++m) py.push_back(plotted(c.mean[m], o.log_y));
        pls->line(static_cast<PLINT>(px.size()), px.data(), py.data());
      });
    }
    pls->lsty(1);
    pls->width(1.0);
    pls->col0(kInk);
    bool log_y = o.log_y;
    pls->slabelfunc(tick_label, &log_y);
    pls->box("bcnsto", x_step, 0, o.log_y ? "bcnstvol" : "bcnstvo", y_step, 0);
    pls->mtex("b", 3.0, 0.5, 0.5, o.x_label.c_str());
    pls->mtex("l", y_label_disp, 0.5, 0.5, o.y_label.c_str());
    if (!o.title.empty()) pls->mtex("t", 1.2, 0.5, 0.5, o.title.c_str());

    if (!curves.empty()) {
      const auto n = static_cast<PLINT>(curves.size());
      std::vector<PLINT> opts(curves.size(), PL_LEGEND_LINE), text_colors(curves.size(), kInk);
      std::vector<const char*> text;
      for (const Curve& c : curves) text.push_back(c.label.c_str());
      PLFLT w = 0.0, h = 0.0;
      pls->legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                  PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_VIEWPORT, 0.012, 0.015,
                  line_len, kBackground, kInk, 1, 0, 0, n, opts.data(), 0.7, 1.0, spacing, 0.0, text_colors.data(),
                  text.data(), nullptr, nullptr, nullptr, nullptr, line_colors.data(), line_styles.data(),
                  line_widths.data(), nullptr, nullptr, nullptr, nullptr);
    }
  }  // the stream's destructor ends it and writes the file

  std::error_code ec;
  if (!fs::exists(tmp, ec) || fs::file_size(tmp, ec) == 0) {
    fs::remove(tmp, ec);
    throw std::runtime_error(o.out_file + ": PLplot wrote nothing");
  }
  fs::rename(tmp, o.out_file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(o.out_file + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace experiments
