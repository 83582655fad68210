// The compare command's plot (analysis_output.h): one square panel per quantity, the peaks' rise
// above the baseline, B (predicted) against A (measured), as the FDS Validation Guide draws them.
// Drawn here on the CPU with stb's easy font (the CLI builds without the viewer's libraries).
#include <fmt/format.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <vector>

#include "analysis_output.h"
#include "text_format.h"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace ts::cli {
namespace {

struct Colour {
  std::uint8_t r, g, b;
};
constexpr Colour kInk{20, 20, 20}, kGrid{215, 215, 215}, kBand{150, 150, 150}, kPoint{31, 90, 180};

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), rgb_(static_cast<std::size_t>(w) * h * 3, 255) {}
  void Fill(double x0, double y0, double x1, double y1, Colour c) {
    for (int y = std::max(0, static_cast<int>(std::floor(y0))); y < std::min(h_, static_cast<int>(std::ceil(y1))); ++y)
      for (int x = std::max(0, static_cast<int>(std::floor(x0))); x < std::min(w_, static_cast<int>(std::ceil(x1)));
           ++x)
        Put(x, y, c);
  }
  // A line `width` pixels wide; with `dash` > 0, drawn `dash` pixels on, `dash` off.
  void Line(double x0, double y0, double x1, double y1, Colour c, double width = 1.5, double dash = 0) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, static_cast<int>(length * 2));
    for (int i = 0; i <= steps; ++i) {
      const double f = static_cast<double>(i) / steps;
      if (dash > 0 && std::fmod(f * length, 2 * dash) > dash) continue;
      const double x = x0 + f * (x1 - x0), y = y0 + f * (y1 - y0);
      Fill(x - width / 2, y - width / 2, x + width / 2, y + width / 2, c);
    }
  }
  // Text with its top left at (x, y), `scale` times stb's 7-pixel font.
  void Text(double x, double y, const std::string& text, Colour c, double scale = 2) {
    std::vector<char> quads(text.size() * 1024 + 64);  // up to 16 quads of 64 bytes a character
    const int n = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, quads.data(),
                                      static_cast<int>(quads.size()));
    const auto* v = reinterpret_cast<const float*>(quads.data());
    for (int q = 0; q < n; ++q, v += 16)  // four vertices of x, y, z and a colour each
      Fill(x + v[0] * scale, y + v[1] * scale, x + v[8] * scale, y + v[9] * scale, c);
  }
  static double TextWidth(const std::string& text, double scale = 2) {
    return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
  }
  bool Write(const std::string& path) const {
    return stbi_write_png(path.c_str(), w_, h_, 3, rgb_.data(), w_ * 3) != 0;
  }

 private:
  void Put(int x, int y, Colour c) {
    std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
  int w_, h_;
  std::vector<std::uint8_t> rgb_;
};

// A round step for about `n` ticks over [0, top].
double TickStep(double top, int n) {
  const double raw = top / n;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

struct Peak {
  double measured, predicted;
};

void DrawPanel(Canvas& c, double left, double top, double size, const std::string& quantity, const std::string& unit,
               const std::vector<Peak>& peaks, double band_pct, const client::CompareRequest& q) {
  double high = 0;
  for (const Peak& p : peaks) high = std::max({high, p.measured, p.predicted});
  if (!(high > 0)) high = 1;
  const double step = TickStep(high * 1.05, 5);
  const double range = std::ceil(high * 1.05 / step) * step;
  const double x0 = left + 90, y1 = top + size - 70, side = size - 150;  // the plot area's corners
  const double y0 = y1 - side, x1 = x0 + side;
  auto px = [&](double v) { return x0 + v / range * side; };
  auto py = [&](double v) { return y1 - v / range * side; };
  for (double v = 0; v <= range + step / 2; v += step) {
    c.Line(px(v), y0, px(v), y1, kGrid, 1);
    c.Line(x0, py(v), x1, py(v), kGrid, 1);
    const std::string label = fmt::format("{:g}", v);
    c.Text(px(v) - Canvas::TextWidth(label) / 2, y1 + 8, label, kInk);
    c.Text(x0 - Canvas::TextWidth(label) - 8, py(v) - 7, label, kInk);
  }
  c.Line(x0, y1, x1, y1, kInk, 2);
  c.Line(x0, y0, x0, y1, kInk, 2);
  c.Line(px(0), py(0), px(range), py(range), kInk, 1.5);
  for (double f : {1 + band_pct / 100, 1 - band_pct / 100}) {
    const double end = f > 1 ? range / f : range;  // to where the line leaves the square
    c.Line(px(0), py(0), px(end), py(end * f), kBand, 1.5, 6);
  }
  for (const Peak& p : peaks) {
    const double x = px(p.measured), y = py(p.predicted);
    c.Fill(x - 4, y - 4, x + 4, y + 4, kPoint);
  }
  const std::string title = fmt::format("{} rise above baseline, {} ({} points)", quantity, unit, peaks.size());
  c.Text(left + 8, top + 10, title, kInk);
  c.Text(x0 + 10, y0 + 10, fmt::format("solid: equal; dashed: +-{:g} %", band_pct), kBand);
  const std::string xlabel = fmt::format("measured ({}), {}", q.experiment_a, unit);
  c.Text((x0 + x1) / 2 - Canvas::TextWidth(xlabel) / 2, y1 + 34, xlabel, kInk);
  c.Text(left + 8, y0 - 24, fmt::format("predicted ({}), {}", q.experiment_b, unit), kInk);
}

}  // namespace

Status WriteComparePlot(const client::CompareRequest& q, const client::CompareResult& result, double band_pct,
                        const std::string& path) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<Peak>> by_quantity;
  std::map<std::string, std::string> units;
  for (const auto& x : result.comparisons) {
    if (!by_quantity.count(x.quantity)) order.push_back(x.quantity);
    units[x.quantity] = x.unit;
    by_quantity[x.quantity].push_back({std::abs(x.peak_a - x.baseline_a), std::abs(x.peak_b - x.baseline_b)});
  }
  constexpr int kPanel = 620;
  Canvas canvas(kPanel * static_cast<int>(std::max<std::size_t>(1, order.size())), kPanel);
  for (std::size_t i = 0; i < order.size(); ++i)
    DrawPanel(canvas, static_cast<double>(i) * kPanel, 0, kPanel, order[i], units[order[i]], by_quantity[order[i]],
              band_pct, q);
  const std::filesystem::path file(path);
  if (file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
  }
  if (!canvas.Write(path)) return Status::IoError(path + ": cannot write the PNG");
  return Status::Ok();
}

}  // namespace ts::cli
