#include "ts/render/plot_canvas.h"

#include <algorithm>
#include <cmath>

namespace ts::render {
namespace {

const BitmapFont::Glyph* FindGlyph(const BitmapFont& font, char32_t c) {
  if (auto it = font.glyphs.find(c); it != font.glyphs.end()) return &it->second;
  if (auto it = font.glyphs.find(U'?'); it != font.glyphs.end()) return &it->second;
  return nullptr;
}

float DistanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const float t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

}  // namespace

Rgba ToRgba(const glm::vec3& rgb, std::uint8_t alpha) {
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(rgb.r), byte(rgb.g), byte(rgb.b), alpha};
}

std::vector<char32_t> DecodeUtf8(std::string_view text) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int extra = lead < 0x80 ? 0 : (lead >> 5) == 0x6 ? 1 : (lead >> 4) == 0xE ? 2 : (lead >> 3) == 0x1E ? 3 : -1;
    const bool truncated = extra > 0 && i + static_cast<std::size_t>(extra) >= text.size();
    if (extra < 0 || truncated) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? lead : lead & (0x3F >> extra);
    bool good = true;
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      good = good && (next >> 6) == 0x2;
      c = (c << 6) | (next & 0x3F);
    }
    out.push_back(good ? c : 0xFFFD);
    i += good ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

PlotCanvas::PlotCanvas(int width, int height, Rgba background) {
  image_.width = std::max(width, 1);
  image_.height = std::max(height, 1);
  image_.rgba.resize(static_cast<std::size_t>(image_.width) * static_cast<std::size_t>(image_.height) * 4);
  for (std::size_t i = 0; i < image_.rgba.size(); i += 4) {
    image_.rgba[i] = background.r, image_.rgba[i + 1] = background.g;
    image_.rgba[i + 2] = background.b, image_.rgba[i + 3] = background.a;
  }
}

Rgba PlotCanvas::Pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return {0, 0, 0, 0};
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + static_cast<std::size_t>(x)) * 4;
  return {image_.rgba[i], image_.rgba[i + 1], image_.rgba[i + 2], image_.rgba[i + 3]};
}

void PlotCanvas::Blend(int x, int y, Rgba colour, float coverage) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
  const float a = std::clamp(coverage, 0.0f, 1.0f) * (colour.a / 255.0f);
  if (a <= 0) return;
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + static_cast<std::size_t>(x)) * 4;
  auto mix = [a](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + (static_cast<float>(over) - under) * a));
  };
  image_.rgba[i] = mix(image_.rgba[i], colour.r);
  image_.rgba[i + 1] = mix(image_.rgba[i + 1], colour.g);
  image_.rgba[i + 2] = mix(image_.rgba[i + 2], colour.b);
  image_.rgba[i + 3] = static_cast<std::uint8_t>(std::lround(image_.rgba[i + 3] + (255.0f - image_.rgba[i + 3]) * a));
}

void PlotCanvas::FillRect(float x0, float y0, float x1, float y1, Rgba colour) {
  const int i0 = std::max(0, static_cast<int>(std::ceil(std::min(x0, x1) - 0.5f)));
  const int i1 = std::min(image_.width, static_cast<int>(std::ceil(std::max(x0, x1) - 0.5f)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(std::min(y0, y1) - 0.5f)));
  const int j1 = std::min(image_.height, static_cast<int>(std::ceil(std::max(y0, y1) - 0.5f)));
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) Blend(i, j, colour, 1);
  }
}

void PlotCanvas::StrokeRect(float x0, float y0, float x1, float y1, Rgba colour, float width) {
  FillRect(x0, y0, x1, y0 + width, colour);
  FillRect(x0, y1 - width, x1, y1, colour);
  FillRect(x0, y0 + width, x0 + width, y1 - width, colour);
  FillRect(x1 - width, y0 + width, x1, y1 - width, colour);
}

void PlotCanvas::Line(glm::vec2 a, glm::vec2 b, Rgba colour, float width) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
  const float half = 0.5f * std::max(width, 0.5f);
  const float reach = half + 1;
  const int i0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
  const int i1 = std::min(image_.width - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
  const int j0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
  const int j1 = std::min(image_.height - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const float d = DistanceToSegment(glm::vec2(i + 0.5f, j + 0.5f), a, b);
      Blend(i, j, colour, half + 0.5f - d);
    }
  }
}

void PlotCanvas::Polyline(std::span<const glm::vec2> points, Rgba colour, float width) {
  // Each segment drawn whole would blend twice where two meet; a polyline is thin enough that the
  // darker joints do not show.
  for (std::size_t i = 1; i < points.size(); ++i) Line(points[i - 1], points[i], colour, width);
}

void PlotCanvas::Blit(const Image& source, int x, int y) {
  for (int j = 0; j < source.height; ++j) {
    for (int i = 0; i < source.width; ++i) {
      const std::size_t s =
          (static_cast<std::size_t>(j) * static_cast<std::size_t>(source.width) + static_cast<std::size_t>(i)) * 4;
      Blend(x + i, y + j, {source.rgba[s], source.rgba[s + 1], source.rgba[s + 2], 255}, source.rgba[s + 3] / 255.0f);
    }
  }
}

void PlotCanvas::Text(const BitmapFont& font, glm::vec2 top_left, std::string_view utf8, Rgba colour) {
  float pen = std::round(top_left.x);
  const float top = std::round(top_left.y);
  for (char32_t c : DecodeUtf8(utf8)) {
    const BitmapFont::Glyph* g = FindGlyph(font, c);
    if (g == nullptr) continue;
    const int w = static_cast<int>(std::lround(g->x1 - g->x0)), h = static_cast<int>(std::lround(g->y1 - g->y0));
    // An atlas made with oversampling holds more texels than the quad has pixels: nearest texel.
    const float u0 = g->u0 * font.atlas_width, v0 = g->v0 * font.atlas_height;
    const float du = w > 0 ? (g->u1 - g->u0) * font.atlas_width / w : 0;
    const float dv = h > 0 ? (g->v1 - g->v0) * font.atlas_height / h : 0;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const int u = static_cast<int>(u0 + (i + 0.5f) * du), v = static_cast<int>(v0 + (j + 0.5f) * dv);
        if (u < 0 || v < 0 || u >= font.atlas_width || v >= font.atlas_height) continue;
        const std::uint8_t cover = font.atlas[static_cast<std::size_t>(v) * static_cast<std::size_t>(font.atlas_width) +
                                              static_cast<std::size_t>(u)];
        Blend(static_cast<int>(pen + g->x0) + i, static_cast<int>(top + g->y0) + j, colour, cover / 255.0f);
      }
    }
    pen += g->advance;
  }
}

float PlotCanvas::TextWidth(const BitmapFont& font, std::string_view utf8) {
  float width = 0;
  for (char32_t c : DecodeUtf8(utf8)) {
    if (const BitmapFont::Glyph* g = FindGlyph(font, c)) width += g->advance;
  }
  return width;
}

}  // namespace ts::render
