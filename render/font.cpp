#include "render/font.h"

#include <stb_rect_pack.h>
#include <stb_truetype.h>

#include <fstream>
#include <iterator>

#include "render/error.h"

namespace vtol::render {
namespace {

// Decodes one UTF-8 code point at text[*i], advancing *i; malformed bytes give U+FFFD.
uint32_t NextCodepoint(std::string_view text, size_t* i) {
  const auto byte = [&](size_t k) { return static_cast<uint8_t>(text[k]); };
  const uint8_t b0 = byte(*i);
  int extra = b0 < 0x80           ? 0
              : (b0 >> 5) == 0x6  ? 1
              : (b0 >> 4) == 0xE  ? 2
              : (b0 >> 3) == 0x1E ? 3
                                  : -1;
  if (extra < 0 || *i + static_cast<size_t>(extra) >= text.size()) {
    ++*i;
    return 0xFFFD;
  }
  uint32_t cp = extra == 0 ? b0 : (b0 & (0x3Fu >> extra));
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(*i + static_cast<size_t>(k)) & 0x3Fu);
  *i += static_cast<size_t>(extra) + 1;
  return cp;
}

}  // namespace

Font::Font(const std::filesystem::path& ttf_file, float pixel_height)
    : pixel_height_(pixel_height) {
  std::ifstream in(ttf_file, std::ios::binary);
  if (!in) throw Error("cannot open font '" + ttf_file.string() + "'");
  const std::vector<uint8_t> ttf((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (ttf.empty() ||
      stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0)) == 0) {
    throw Error("'" + ttf_file.string() + "' is not a TrueType font");
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  ascent_px_ = static_cast<float>(ascent) * stbtt_ScaleForPixelHeight(&info, pixel_height);

  ranges_ = {{32, 95, 0}, {0xA0, 96, 0}, {0x391, 57, 0}, {0x2212, 1, 0}};
  size_t total = 0;
  for (Range& r : ranges_) {
    r.offset = total;
    total += r.count;
  }
  // Grow the atlas until every glyph fits.
  for (atlas_size_px_ = 256; atlas_size_px_ <= 4096; atlas_size_px_ *= 2) {
    atlas_.assign(static_cast<size_t>(atlas_size_px_) * static_cast<size_t>(atlas_size_px_), 0);
    stbtt_pack_context pack;
    if (stbtt_PackBegin(&pack, atlas_.data(), atlas_size_px_, atlas_size_px_, 0, 1, nullptr) == 0) {
      continue;
    }
    std::vector<stbtt_packedchar> packed(total);
    std::vector<stbtt_pack_range> pack_ranges;
    for (const Range& r : ranges_) {
      stbtt_pack_range pr{};
      pr.font_size = pixel_height;
      pr.first_unicode_codepoint_in_range = static_cast<int>(r.first);
      pr.num_chars = static_cast<int>(r.count);
      pr.chardata_for_range = &packed[r.offset];
      pack_ranges.push_back(pr);
    }
    stbtt_PackSetOversampling(&pack, 2, 1);  // horizontal oversampling: crisper small text
    const int ok = stbtt_PackFontRanges(&pack, ttf.data(), 0, pack_ranges.data(),
                                        static_cast<int>(pack_ranges.size()));
    stbtt_PackEnd(&pack);
    if (ok == 0) continue;
    glyphs_.clear();
    for (const stbtt_packedchar& c : packed) {
      glyphs_.push_back({static_cast<float>(c.x0), static_cast<float>(c.y0),
                         static_cast<float>(c.x1), static_cast<float>(c.y1), c.xoff, c.yoff,
                         c.xoff2, c.yoff2, c.xadvance});
    }
    return;
  }
  throw Error("font atlas for '" + ttf_file.string() + "' does not fit 4096x4096");
}

const Font::Glyph* Font::Find(uint32_t codepoint) const {
  for (const Range& r : ranges_) {
    if (codepoint >= r.first && codepoint < r.first + r.count) {
      return &glyphs_[r.offset + (codepoint - r.first)];
    }
  }
  return codepoint == '?' ? nullptr : Find('?');
}

float Font::Layout(std::string_view text, float x, float y, std::vector<GlyphQuad>* out) const {
  const float scale = 1.0f / static_cast<float>(atlas_size_px_);
  size_t i = 0;
  while (i < text.size()) {
    const uint32_t codepoint = NextCodepoint(text, &i);
    const Glyph* g = Find(codepoint);
    if (g == nullptr) continue;
    const bool blank = codepoint == ' ' || codepoint == 0xA0;  // advance only
    if (out != nullptr && !blank && g->x1 > g->x0) {
      out->push_back({x + g->xoff, y + g->yoff, x + g->xoff2, y + g->yoff2, g->x0 * scale,
                      g->y0 * scale, g->x1 * scale, g->y1 * scale});
    }
    x += g->xadvance;
  }
  return x;
}

float Font::Width(std::string_view text) const {
  return Layout(text, 0.0f, 0.0f, nullptr);
}

}  // namespace vtol::render
