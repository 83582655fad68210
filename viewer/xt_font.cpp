#include "xt_font.h"

#include <imgui.h>

#include <algorithm>

namespace ts::viewer {

render::BitmapFont PanelFont(float ui_scale) {
  ImFontAtlas atlas;
  ImFontConfig config;
  config.SizePixels = 13.0f * std::clamp(ui_scale, 0.5f, 4.0f);
  // One atlas pixel per picture pixel: the canvas copies glyphs, it does not filter them.
  config.OversampleH = config.OversampleV = 1;
  config.PixelSnapH = true;
  ImFont* font = atlas.AddFontDefault(&config);
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
  render::BitmapFont out;
  out.atlas_width = width;
  out.atlas_height = height;
  out.atlas.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  out.line_height = font->FontSize;
  for (ImWchar c = 0x20; c <= 0xFF; ++c) {
    const ImFontGlyph* g = font->FindGlyphNoFallback(c);
    if (g == nullptr) continue;
    out.glyphs[c] = {g->X0, g->Y0, g->X1, g->Y1, g->U0, g->V0, g->U1, g->V1, g->AdvanceX};
  }
  return out;
}

}  // namespace ts::viewer
