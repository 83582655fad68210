// A CPU canvas for the viewer's 2-D plots (the smoke front's x–t panel, a point's history): filled
// rectangles, anti-aliased lines, images copied in, and text from a bitmap font, all into an Image
// (RGBA8, top row first). Drawing on the CPU gives one picture for the window (shown as a texture),
// the PNG a user saves and the offscreen frame, and lets tests read its pixels without OpenGL.
//
// Coordinates are pixels, origin at the top left, x right, y down; a pixel's centre is at
// (i + 0.5, j + 0.5). Drawing outside the canvas is clipped. Colours are blended over what is there
// by their alpha.
// Thread-safety: a PlotCanvas is a value, used by one thread at a time; BitmapFont is immutable.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ts/render/renderer.h"

namespace ts::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};
// A colour in [0, 1] as Rgba.
Rgba ToRgba(const glm::vec3& rgb, std::uint8_t alpha = 255);

// Glyphs rasterised into an 8-bit coverage atlas (e.g. Dear ImGui's default font), in pixels.
struct BitmapFont {
  struct Glyph {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the quad relative to the pen, y from the line's top
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // its place in the atlas, 0..1
    float advance = 0;
  };
  int atlas_width = 0, atlas_height = 0;
  std::vector<std::uint8_t> atlas;  // coverage 0..255, row-major
  std::unordered_map<char32_t, Glyph> glyphs;
  float line_height = 13;  // pixels from one line's top to the next
};

// The code points of UTF-8 `text`; a malformed byte reads as U+FFFD.
std::vector<char32_t> DecodeUtf8(std::string_view text);

class PlotCanvas {
 public:
  PlotCanvas(int width, int height, Rgba background);
  // Draws on `image` (of at least 1 x 1 pixels, rgba of its size).
  explicit PlotCanvas(Image image) : image_(std::move(image)) {}

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  const Image& image() const { return image_; }
  Image Take() { return std::move(image_); }
  Rgba Pixel(int x, int y) const;

  // The pixels whose centres lie in [x0, x1) x [y0, y1).
  void FillRect(float x0, float y0, float x1, float y1, Rgba colour);
  // The outline of that rectangle, `width` pixels wide, inside it.
  void StrokeRect(float x0, float y0, float x1, float y1, Rgba colour, float width = 1);
  // A segment `width` pixels wide with round ends, its edge smoothed over one pixel.
  void Line(glm::vec2 a, glm::vec2 b, Rgba colour, float width = 1);
  // Segments through `points` in order.
  void Polyline(std::span<const glm::vec2> points, Rgba colour, float width = 1);
  // `source` copied with its top left at (x, y), blended by its alpha.
  void Blit(const Image& source, int x, int y);

  // Text with its top left at `top_left`; a code point the font lacks is drawn as '?'.
  void Text(const BitmapFont& font, glm::vec2 top_left, std::string_view utf8, Rgba colour);
  static float TextWidth(const BitmapFont& font, std::string_view utf8);

 private:
  void Blend(int x, int y, Rgba colour, float coverage);
  Image image_;
};

}  // namespace ts::render
