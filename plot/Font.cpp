#include "plot/Font.h"

#include <fontconfig/fontconfig.h>
#include <stb/stb_truetype.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

namespace eurosim::plot {

struct Font::Impl {
  std::vector<unsigned char> data;  // stbtt_fontinfo points into this buffer: never resized after init
  stbtt_fontinfo info{};
  float ascent_units = 0;
  float descent_units = 0;  // positive
  float cap_units = 0;
};

namespace {

constexpr int kBorder = 1;  // px of empty border around a rasterised line

std::string font_error(const std::string& path, const std::string& reason) {
  return "cannot load the plot font " + path + ": " + reason +
         " (install fonts-dejavu-core, or set EUROSIM_FONT to a .ttf file)";
}

int next_codepoint(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  int length = 0;
  std::uint32_t cp = 0;
  if (b0 < 0x80) { length = 1; cp = b0; }
  else if ((b0 & 0xE0) == 0xC0) { length = 2; cp = b0 & 0x1Fu; }
  else if ((b0 & 0xF0) == 0xE0) { length = 3; cp = b0 & 0x0Fu; }
  else if ((b0 & 0xF8) == 0xF0) { length = 4; cp = b0 & 0x07u; }
  else { ++i; return 0xFFFD; }
  if (i + static_cast<std::size_t>(length) > s.size()) { ++i; return 0xFFFD; }
  for (int k = 1; k < length; ++k) {
    const unsigned char b = byte(i + static_cast<std::size_t>(k));
    if ((b & 0xC0) != 0x80) { ++i; return 0xFFFD; }
    cp = (cp << 6) | (b & 0x3Fu);
  }
  i += static_cast<std::size_t>(length);
  return cp > 0x10FFFF ? 0xFFFD : static_cast<int>(cp);
}

}  // namespace

std::vector<std::uint32_t> decode_utf8(std::string_view text) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < text.size();) out.push_back(static_cast<std::uint32_t>(next_codepoint(text, i)));
  return out;
}

namespace {

bool same_family(const char* a, const std::string& b) {
  if (std::strlen(a) != b.size()) return false;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

/// The file fontconfig has for `family`, or "" when it has none of that family (or no configuration).
std::string fontconfig_file(const std::string& family) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (config == nullptr) return "";
  std::string file;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
  if (pattern != nullptr) {
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern* match = FcFontMatch(config, pattern, &result);
    FcChar8* found_family = nullptr;
    FcChar8* found_file = nullptr;
    if (match != nullptr && FcPatternGetString(match, FC_FAMILY, 0, &found_family) == FcResultMatch &&
        FcPatternGetString(match, FC_FILE, 0, &found_file) == FcResultMatch &&
        same_family(reinterpret_cast<const char*>(found_family), family)) {
      file = reinterpret_cast<const char*>(found_file);
    }
    if (match != nullptr) FcPatternDestroy(match);
    FcPatternDestroy(pattern);
  }
  FcConfigDestroy(config);
  return file;
}

}  // namespace

FontLookup find_font(const char* env_font, const std::string& debian_path, const std::string& family) {
  FontLookup out;
  if (env_font != nullptr && *env_font != '\0') {
    out.path = env_font;
    out.how = "$EUROSIM_FONT";
    return out;
  }
  std::error_code ec;
  if (std::filesystem::is_regular_file(debian_path, ec)) {
    out.path = debian_path;
    out.how = "Debian's fonts-dejavu-core";
    return out;
  }
  out.path = fontconfig_file(family);
  if (!out.path.empty()) {
    out.how = "fontconfig";
    return out;
  }
  out.error = "no plot font: $EUROSIM_FONT is not set, " + debian_path + " does not exist and fontconfig knows no \"" +
              family + "\" (install fonts-dejavu-core, or set EUROSIM_FONT to a .ttf file)";
  return out;
}

FontLookup Font::lookup() { return find_font(std::getenv("EUROSIM_FONT"), kDebianDejaVuSans, "DejaVu Sans"); }

std::string Font::default_path() {
  const FontLookup found = lookup();
  return found.path.empty() ? kDebianDejaVuSans : found.path;
}

const Font* Font::shared(std::string& error) {
  const FontLookup found = lookup();
  if (found.path.empty()) {
    error = found.error;
    return nullptr;
  }
  return cached(found.path, error);
}

const Font* Font::cached(const std::string& path, std::string& error) {
  // Keyed by path so that tests (and EUROSIM_FONT changes) can point at another file in the same process;
  // entries are never erased, which keeps every returned pointer valid.
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Font>> fonts;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = fonts.find(path); it != fonts.end()) return it->second.get();

  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = font_error(path, std::string("cannot open: ") + std::strerror(errno));
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  impl->data.resize(size > 0 ? static_cast<std::size_t>(size) : 0);
  if (!in.read(reinterpret_cast<char*>(impl->data.data()), static_cast<std::streamsize>(impl->data.size()))) {
    error = font_error(path, "cannot read the file");
    return nullptr;
  }
  const int offset = impl->data.empty() ? -1 : stbtt_GetFontOffsetForIndex(impl->data.data(), 0);
  if (offset < 0 || stbtt_InitFont(&impl->info, impl->data.data(), offset) == 0) {
    error = font_error(path, "not a TrueType font");
    return nullptr;
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&impl->info, &ascent, &descent, &gap);
  impl->ascent_units = static_cast<float>(ascent);
  impl->descent_units = static_cast<float>(-descent);
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  impl->cap_units = stbtt_GetCodepointBox(&impl->info, 'H', &x0, &y0, &x1, &y1) != 0
                        ? static_cast<float>(y1) : impl->ascent_units * 0.75f;
  std::unique_ptr<Font> font(new Font(std::move(impl)));
  return fonts.emplace(path, std::move(font)).first->second.get();
}

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::~Font() = default;

namespace {
float scale_of(const stbtt_fontinfo& info, float size_px) {
  return stbtt_ScaleForMappingEmToPixels(&info, std::max(size_px, 1.0f));
}
}  // namespace

float Font::ascent(float size_px) const { return impl_->ascent_units * scale_of(impl_->info, size_px); }
float Font::descent(float size_px) const { return impl_->descent_units * scale_of(impl_->info, size_px); }
float Font::cap_height(float size_px) const { return impl_->cap_units * scale_of(impl_->info, size_px); }

float Font::text_width(std::string_view text, float size_px) const {
  const float scale = scale_of(impl_->info, size_px);
  float width = 0;
  int previous = 0;
  for (const std::uint32_t u : decode_utf8(text)) {
    const int cp = static_cast<int>(u);
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, cp, &advance, &lsb);
    if (previous != 0) width += static_cast<float>(stbtt_GetCodepointKernAdvance(&impl_->info, previous, cp)) * scale;
    width += static_cast<float>(advance) * scale;
    previous = cp;
  }
  return width;
}

TextMask Font::rasterise(std::string_view text, float size_px) const {
  const stbtt_fontinfo& info = impl_->info;
  const float scale = scale_of(info, size_px);
  TextMask mask;
  mask.pen_x = static_cast<float>(kBorder);
  const int above = static_cast<int>(std::ceil(ascent(size_px)));
  mask.baseline = static_cast<float>(kBorder + above);
  mask.width = static_cast<int>(std::ceil(text_width(text, size_px))) + 2 * kBorder;
  mask.height = kBorder + above + static_cast<int>(std::ceil(descent(size_px))) + kBorder;
  mask.coverage.assign(static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height), 0);

  std::vector<unsigned char> glyph;
  float pen = mask.pen_x;
  int previous = 0;
  for (const std::uint32_t u : decode_utf8(text)) {
    const int cp = static_cast<int>(u);
    if (previous != 0) pen += static_cast<float>(stbtt_GetCodepointKernAdvance(&info, previous, cp)) * scale;
    const float origin = std::floor(pen);
    const float shift = pen - origin;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBoxSubpixel(&info, cp, scale, scale, shift, 0, &x0, &y0, &x1, &y1);
    const int gw = x1 - x0, gh = y1 - y0;
    if (gw > 0 && gh > 0) {
      glyph.assign(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh), 0);
      stbtt_MakeCodepointBitmapSubpixel(&info, glyph.data(), gw, gh, gw, scale, scale, shift, 0, cp);
      // Glyph edges that touch (kerned pairs) add up; everything is clipped to the mask.
      const int left = static_cast<int>(origin) + x0, top = static_cast<int>(mask.baseline) + y0;
      for (int gy = 0; gy < gh; ++gy) {
        const int my = top + gy;
        if (my < 0 || my >= mask.height) continue;
        for (int gx = 0; gx < gw; ++gx) {
          const int mx = left + gx;
          if (mx < 0 || mx >= mask.width) continue;
          std::uint8_t& cell = mask.coverage[static_cast<std::size_t>(my * mask.width + mx)];
          cell = static_cast<std::uint8_t>(std::min(255, cell + glyph[static_cast<std::size_t>(gy * gw + gx)]));
        }
      }
    }
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&info, cp, &advance, &lsb);
    pen += static_cast<float>(advance) * scale;
    previous = cp;
  }
  return mask;
}

}  // namespace eurosim::plot
