#include "bench_plots.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bench_summary.hpp"
#include "cairo_handles.hpp"
#include "plot_parts.hpp"
#include "sample_stats.hpp"

namespace tp::bench {

using hosts::Align;
using hosts::Box;
using hosts::Rgb;
using nlohmann::json;

namespace {

constexpr int kWidth = 900, kHeight = 560;
constexpr Rgb kInk{0.1, 0.1, 0.1}, kGrid{0.85, 0.85, 0.85}, kPaper{0.65, 0.65, 0.65};

Rgb colourOf(std::size_t i, std::size_t n) {
  return hosts::viridis(n > 1 ? 0.85 * double(i) / double(n - 1) : 0.3);
}

struct Bar {
  std::string label;
  std::optional<double> value, err, paper, paper_err;
};

// A y axis from 0 to `top` with grid lines, in `area`; returns the value-to-y mapping.
struct Axis {
  Box area;
  double lo = 0, hi = 1;
  double y(double v) const { return area.y + area.h * (1.0 - (v - lo) / (hi - lo)); }
};

double niceStep(double range) {
  const double raw = range / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

void drawAxis(cairo_t* cr, const Axis& a, const std::string& label) {
  const double step = niceStep(a.hi - a.lo);
  hosts::setFont(cr, 12);
  const double first = std::ceil(a.lo / step - 1e-9);
  for (int k = 0;; ++k) {
    double v = (first + k) * step;
    if (v > a.hi + 1e-9 * step) break;
    if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0"
    hosts::setColour(cr, kGrid);
    cairo_move_to(cr, a.area.x, a.y(v));
    cairo_line_to(cr, a.area.x + a.area.w, a.y(v));
    cairo_stroke(cr);
    hosts::setColour(cr, kInk);
    hosts::drawText(cr, a.area.x - 6, a.y(v) + 4, hosts::formatValue(v), Align::right);
  }
  cairo_save(cr);
  cairo_translate(cr, a.area.x - 58, a.area.y + a.area.h / 2);
  cairo_rotate(cr, -M_PI / 2);
  hosts::drawText(cr, 0, 0, label, Align::centre);
  cairo_restore(cr);
}

void title(cairo_t* cr, const std::string& text) {
  hosts::setColour(cr, kInk);
  hosts::setFont(cr, 16, true);
  hosts::drawText(cr, kWidth / 2.0, 28, text, Align::centre);
}

void errorBar(cairo_t* cr, const Axis& a, double x, double v, double e) {
  hosts::setColour(cr, kInk);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, x, a.y(std::max(a.lo, v - e)));
  cairo_line_to(cr, x, a.y(std::min(a.hi, v + e)));
  cairo_move_to(cr, x - 5, a.y(std::min(a.hi, v + e)));
  cairo_line_to(cr, x + 5, a.y(std::min(a.hi, v + e)));
  cairo_move_to(cr, x - 5, a.y(std::max(a.lo, v - e)));
  cairo_line_to(cr, x + 5, a.y(std::max(a.lo, v - e)));
  cairo_stroke(cr);
}

void barChart(const std::filesystem::path& file, const std::string& heading,
              const std::string& y_label, const std::vector<Bar>& bars, double top) {
  hosts::SurfacePtr s = hosts::makeImageSurface(kWidth, kHeight);
  hosts::ContextPtr c = hosts::makeContext(s.get());
  cairo_t* cr = c.get();
  hosts::fillBackground(cr);
  title(cr, heading);
  for (const Bar& b : bars) {
    if (b.value) top = std::max(top, *b.value + b.err.value_or(0));
    if (b.paper) top = std::max(top, *b.paper + b.paper_err.value_or(0));
  }
  const Axis a{{90, 50, kWidth - 120.0, kHeight - 150.0}, 0, top > 0 ? top * 1.08 : 1};
  drawAxis(cr, a, y_label);
  const double slot = a.area.w / double(std::max<std::size_t>(bars.size(), 1));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const double x0 = a.area.x + slot * double(i) + slot * 0.15, w = slot * 0.35;
    if (b.value) {
      hosts::setColour(cr, colourOf(i, bars.size()));
      cairo_rectangle(cr, x0, a.y(*b.value), w, a.y(0) - a.y(*b.value));
      cairo_fill(cr);
      if (b.err) errorBar(cr, a, x0 + w / 2, *b.value, *b.err);
    }
    if (b.paper) {
      hosts::setColour(cr, kPaper);
      cairo_rectangle(cr, x0 + w, a.y(*b.paper), w, a.y(0) - a.y(*b.paper));
      cairo_fill(cr);
      if (b.paper_err) errorBar(cr, a, x0 + 1.5 * w, *b.paper, *b.paper_err);
    }
    hosts::setColour(cr, kInk);
    hosts::drawFittedText(cr, x0 + w, a.y(0) + 20, b.label, slot * 0.95, 12, false, Align::centre);
  }
  hosts::drawLegend(cr, kWidth - 250.0, kHeight - 70.0, 230,
                    {{colourOf(0, 1), "ours (colour per planner)"}, {kPaper, "paper, Table II"}});
  hosts::writePng(s.get(), file);
}

std::optional<double> num(const json& j) {
  return j.is_number() ? std::optional<double>(j.get<double>()) : std::nullopt;
}

std::vector<std::vector<double>> ratiosOf(const json& planners, const std::vector<TrialRow>& rows) {
  std::vector<std::vector<double>> out;
  for (const json& p : planners) {
    std::vector<double> v;
    for (const TrialRow& r : rows)
      if (r.planner == p["name"].get<std::string>())
        if (auto c = r.costRatio()) v.push_back(*c);
    std::sort(v.begin(), v.end());
    out.push_back(v);
  }
  return out;
}

void boxPlot(cairo_t* cr, const Axis& a, double x, double w, const std::vector<double>& v,
             const Rgb& colour) {
  if (v.empty()) return;
  const double q1 = hosts::nearestRank(v, 0.25), q2 = hosts::nearestRank(v, 0.5),
               q3 = hosts::nearestRank(v, 0.75);
  const double p5 = hosts::nearestRank(v, 0.05), p95 = hosts::nearestRank(v, 0.95);
  hosts::setColour(cr, colour, 0.8);
  cairo_rectangle(cr, x, a.y(q3), w, a.y(q1) - a.y(q3));
  cairo_fill(cr);
  hosts::setColour(cr, kInk);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, x, a.y(q2));
  cairo_line_to(cr, x + w, a.y(q2));
  cairo_move_to(cr, x + w / 2, a.y(q3));
  cairo_line_to(cr, x + w / 2, a.y(p95));
  cairo_move_to(cr, x + w / 2, a.y(q1));
  cairo_line_to(cr, x + w / 2, a.y(p5));
  cairo_stroke(cr);
  for (double o : v)
    if (o < p5 || o > p95) {
      cairo_arc(cr, x + w / 2, a.y(o), 2.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
}

void costRatioPlot(const std::filesystem::path& file, const json& planners,
                   const std::vector<TrialRow>& rows) {
  hosts::SurfacePtr s = hosts::makeImageSurface(kWidth, kHeight);
  hosts::ContextPtr c = hosts::makeContext(s.get());
  cairo_t* cr = c.get();
  hosts::fillBackground(cr);
  title(cr, "Path cost / oracle cost (successful trials)");
  const auto ratios = ratiosOf(planners, rows);
  double lo = 1.0, hi = 1.0;
  for (const auto& v : ratios)
    if (!v.empty()) lo = std::min(lo, v.front()), hi = std::max(hi, v.back());
  const double pad = std::max(0.02, 0.05 * (hi - lo));
  // The legend below takes a line per planner.
  const double h = kHeight - 110.0 - 20.0 * double(ratios.size());
  // Left: box plots (box: quartiles, whiskers: p5 to p95, dots beyond).
  const Axis box{{90, 50, 340, h}, lo - pad, hi + pad};
  drawAxis(cr, box, "cost ratio");
  const double slot = box.area.w / double(std::max<std::size_t>(ratios.size(), 1));
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    boxPlot(cr, box, box.area.x + slot * (double(i) + 0.25), slot * 0.5, ratios[i],
            colourOf(i, ratios.size()));
    hosts::setColour(cr, kInk);
    hosts::drawFittedText(cr, box.area.x + slot * (double(i) + 0.5), box.area.y + box.area.h + 20,
                          planners[i]["name"].get<std::string>(), slot * 0.95, 11, false,
                          Align::centre);
  }
  // Right: the empirical CDF, cost ratio along x.
  const Box cdf{540, 50, 330, h};
  const Axis frac{cdf, 0, 1};
  drawAxis(cr, frac, "fraction of successes");
  auto xOf = [&](double v) { return cdf.x + cdf.w * (v - (lo - pad)) / (hi - lo + 2 * pad); };
  hosts::setFont(cr, 12);
  hosts::drawText(cr, cdf.x, cdf.y + cdf.h + 18, hosts::formatValue(lo - pad), Align::centre);
  hosts::drawText(cr, cdf.x + cdf.w, cdf.y + cdf.h + 18, hosts::formatValue(hi + pad),
                  Align::centre);
  hosts::drawText(cr, cdf.x + cdf.w / 2, cdf.y + cdf.h + 18, "cost ratio", Align::centre);
  std::vector<hosts::LegendEntry> legend;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    const auto& v = ratios[i];
    legend.push_back({colourOf(i, ratios.size()), planners[i]["name"].get<std::string>() + ": " +
                                                      planners[i]["label"].get<std::string>()});
    if (v.empty()) continue;
    hosts::setColour(cr, colourOf(i, ratios.size()));
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, xOf(v.front()), frac.y(0));
    for (std::size_t k = 0; k < v.size(); ++k) {
      cairo_line_to(cr, xOf(v[k]), frac.y(double(k) / double(v.size())));
      cairo_line_to(cr, xOf(v[k]), frac.y(double(k + 1) / double(v.size())));
    }
    cairo_stroke(cr);
  }
  hosts::drawLegend(cr, 90, cdf.y + cdf.h + 34, kWidth - 120.0, legend);
  hosts::writePng(s.get(), file);
}

}  // namespace

void writeBenchPlots(const std::filesystem::path& dir, const json& summary,
                     const std::vector<TrialRow>& rows) {
  const json& planners = summary["planners"];
  std::vector<Bar> success, cpu;
  for (const json& p : planners) {
    const json& paper = p["paper"];
    const std::string label = p["label"].get<std::string>();
    success.push_back({label, num(p["success_pct"]), std::nullopt,
                       paper.contains("success_pct") ? num(paper["success_pct"]) : std::nullopt,
                       std::nullopt});
    Bar b{label, num(p["cpu_ms"]["mean"]), num(p["cpu_ms"]["sd"]), std::nullopt, std::nullopt};
    if (paper.contains("cpu_ms"))
      b.paper = num(paper["cpu_ms"]["mean"]), b.paper_err = num(paper["cpu_ms"]["sd"]);
    cpu.push_back(b);
  }
  barChart(dir / "success.png", "Success per planner", "success [%]", success, 100.0);
  barChart(dir / "cpu.png", "Planning CPU per trial (mean ± SD)", "CPU [ms]", cpu, 0.0);
  costRatioPlot(dir / "cost_ratio.png", planners, rows);
}

}  // namespace tp::bench
