#include "lib/fleet/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/certificate/html_escape.h"
#include "lib/fleet/stats.h"

namespace orc::fleet {
namespace {

using certificate::HtmlEscape;

constexpr int kWidth = 560, kHeight = 300;
constexpr double kLeft = 56, kRight = 16, kTop = 34, kBottom = 46;

std::string N(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", std::fabs(v) < 0.05 ? 0.0 : v);
  return buf;
}

std::string Tick(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

std::string Open(const std::string& title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(kWidth) + " " +
         std::to_string(kHeight) + "\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
         std::to_string(kHeight) + "\" role=\"img\" aria-label=\"" + HtmlEscape(title) +
         "\" font-family=\"DejaVu Sans,Arial,sans-serif\">\n<text x=\"" + N(kWidth / 2.0) +
         "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" fill=\"#222\">" + HtmlEscape(title) +
         "</text>\n";
}

// A linear map from [lo, hi] to [a, b].
struct Scale {
  double lo, hi, a, b;
  double operator()(double v) const { return a + (v - lo) / (hi - lo) * (b - a); }
};

std::string Axes(const Scale& x, const Scale& y, const std::vector<double>& xt,
                 const std::vector<double>& yt, const std::string& x_label,
                 const std::string& y_label) {
  std::string s;
  for (double t : yt) {
    s += "<line x1=\"" + N(kLeft) + "\" y1=\"" + N(y(t)) + "\" x2=\"" + N(kWidth - kRight) +
         "\" y2=\"" + N(y(t)) + "\" stroke=\"#e1e5ea\"/>\n<text x=\"" + N(kLeft - 6) + "\" y=\"" +
         N(y(t) + 4) + "\" text-anchor=\"end\" font-size=\"11\" fill=\"#555\">" + Tick(t) +
         "</text>\n";
  }
  for (double t : xt) {
    s += "<line x1=\"" + N(x(t)) + "\" y1=\"" + N(kHeight - kBottom) + "\" x2=\"" + N(x(t)) +
         "\" y2=\"" + N(kHeight - kBottom + 5) + "\" stroke=\"#555\"/>\n<text x=\"" + N(x(t)) +
         "\" y=\"" + N(kHeight - kBottom + 18) +
         "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">" + Tick(t) + "</text>\n";
  }
  s += "<rect x=\"" + N(kLeft) + "\" y=\"" + N(kTop) + "\" width=\"" + N(kWidth - kLeft - kRight) +
       "\" height=\"" + N(kHeight - kTop - kBottom) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  s += "<text x=\"" + N((kLeft + kWidth - kRight) / 2) + "\" y=\"" + N(kHeight - 8) +
       "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#333\">" + HtmlEscape(x_label) +
       "</text>\n";
  s += "<text x=\"14\" y=\"" + N((kTop + kHeight - kBottom) / 2) + "\" transform=\"rotate(-90 14 " +
       N((kTop + kHeight - kBottom) / 2) +
       ")\" text-anchor=\"middle\" font-size=\"12\" fill=\"#333\">" + HtmlEscape(y_label) +
       "</text>\n";
  return s;
}

double NiceStep(double rough) {
  if (!(rough > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(rough)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= rough) return m * p;
  }
  return 10 * p;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double step = NiceStep((hi - lo) / std::max(1, target));
  std::vector<double> ticks;
  // Whole multiples of the step, each computed afresh (no drift).
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    ticks.push_back(k == 0 ? 0.0 : k * step);
  }
  return ticks;
}

std::string HistogramSvg(const std::vector<double>& values, const HistogramSpec& spec) {
  std::string s = Open(spec.title);
  if (values.empty()) {
    return s + "<text x=\"" + N(kWidth / 2.0) + "\" y=\"" + N(kHeight / 2.0) +
           "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#777\">no values</text>\n</svg>\n";
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  double lo = Quantile(sorted, spec.clip_quantile), hi = Quantile(sorted, 1 - spec.clip_quantile);
  if (!(hi > lo)) {
    lo = sorted.front() - 0.5;
    hi = sorted.back() + 0.5;
  }
  const double width = NiceStep((hi - lo) / std::max(1, spec.bins));
  lo = std::floor(lo / width) * width;
  hi = std::ceil(hi / width) * width;
  if (!(hi > lo)) hi = lo + width;
  const int bins = std::max(1, int(std::lround((hi - lo) / width)));
  std::vector<int> count(size_t(bins), 0);
  int below = 0, above = 0;
  for (double v : values) {
    int b = int(std::floor((v - lo) / width));
    if (b < 0) ++below;
    if (b >= bins) ++above;
    ++count[size_t(std::clamp(b, 0, bins - 1))];
  }
  const int top = std::max(1, *std::max_element(count.begin(), count.end()));
  const std::vector<double> yt = NiceTicks(0, top, 5);
  const Scale x{lo, hi, kLeft, kWidth - kRight};
  // Headroom above the tallest bar for the notes of clipped values.
  const Scale y{0, std::max(1.12 * top, yt.back()), kHeight - kBottom, kTop};
  s += Axes(x, y, NiceTicks(lo, hi, 7), yt, spec.x_label, "boats");
  for (int b = 0; b < bins; ++b) {
    if (count[size_t(b)] == 0) continue;
    const double x0 = x(lo + b * width), x1 = x(lo + (b + 1) * width);
    s += "<rect x=\"" + N(x0 + 0.5) + "\" y=\"" + N(y(count[size_t(b)])) + "\" width=\"" +
         N(std::max(0.5, x1 - x0 - 1)) + "\" height=\"" + N(y(0) - y(count[size_t(b)])) +
         "\" fill=\"#3f7fbf\"><title>" + Tick(lo + b * width) + " to " +
         Tick(lo + (b + 1) * width) + ": " + std::to_string(count[size_t(b)]) + "</title></rect>\n";
  }
  if (lo < 0 && hi > 0) {
    s += "<line x1=\"" + N(x(0)) + "\" y1=\"" + N(kTop) + "\" x2=\"" + N(x(0)) + "\" y2=\"" +
         N(kHeight - kBottom) + "\" stroke=\"#c0392b\" stroke-dasharray=\"4 3\"/>\n";
  }
  auto note = [&](int n, double at, const char* anchor, const char* arrow) {
    if (n == 0) return;
    s += "<text x=\"" + N(at) + "\" y=\"" + N(kTop + 14) + "\" text-anchor=\"" + anchor +
         "\" font-size=\"11\" fill=\"#c0392b\">" + (std::string(arrow) == "<" ? "\u2190 " : "") +
         std::to_string(n) + " beyond" + (std::string(arrow) == ">" ? " \u2192" : "") + "</text>\n";
  };
  note(below, kLeft + 4, "start", "<");
  note(above, kWidth - kRight - 4, "end", ">");
  return s + "</svg>\n";
}

std::string ScatterSvg(const std::vector<ScatterPoint>& points, const ScatterSpec& spec) {
  std::string s = Open(spec.title);
  if (points.empty()) {
    return s + "<text x=\"" + N(kWidth / 2.0) + "\" y=\"" + N(kHeight / 2.0) +
           "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#777\">no values</text>\n</svg>\n";
  }
  double lo_x = points[0].x, hi_x = lo_x, lo_y = points[0].y, hi_y = lo_y;
  for (const auto& p : points) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  if (spec.identity_line) {  // the same range on both axes
    lo_x = lo_y = std::min(lo_x, lo_y);
    hi_x = hi_y = std::max(hi_x, hi_y);
  }
  auto pad = [](double* lo, double* hi) {
    const double m = *hi > *lo ? 0.04 * (*hi - *lo) : 1;
    *lo -= m;
    *hi += m;
  };
  pad(&lo_x, &hi_x);
  pad(&lo_y, &hi_y);
  const Scale x{lo_x, hi_x, kLeft, kWidth - kRight};
  const Scale y{lo_y, hi_y, kHeight - kBottom, kTop};
  s += Axes(x, y, NiceTicks(lo_x, hi_x, 6), NiceTicks(lo_y, hi_y, 5), spec.x_label, spec.y_label);
  if (spec.identity_line) {
    s += "<line x1=\"" + N(x(lo_x)) + "\" y1=\"" + N(y(lo_x)) + "\" x2=\"" + N(x(hi_x)) +
         "\" y2=\"" + N(y(hi_x)) + "\" stroke=\"#c0392b\" stroke-dasharray=\"4 3\"/>\n";
  }
  for (const auto& p : points) {
    s += "<circle cx=\"" + N(x(p.x)) + "\" cy=\"" + N(y(p.y)) +
         "\" r=\"2.6\" fill=\"#3f7fbf\" fill-opacity=\"0.7\"><title>" + HtmlEscape(p.label) +
         "</title></circle>\n";
  }
  return s + "</svg>\n";
}

}  // namespace orc::fleet
