#pragma once
/// A TrueType font for the plot library: measuring and rasterising one line of UTF-8 text.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace eurosim::plot {

/// One line of text rasterised into an 8-bit coverage mask (0 = empty, 255 = fully inked).
struct TextMask {
  int width = 0;   ///< (px)
  int height = 0;  ///< (px)
  float pen_x = 0;     ///< x of the pen at the start of the text, inside the mask (px)
  float baseline = 0;  ///< y of the baseline from the mask's top edge (px)
  std::vector<std::uint8_t> coverage;  ///< row-major, width * height
};

/// Where the plot font was found, or why it was not.
struct FontLookup {
  std::string path;   ///< the font file ("" when none was found)
  std::string how;    ///< "$EUROSIM_FONT", "Debian's fonts-dejavu-core" or "fontconfig"
  std::string error;  ///< when none was found: every place tried and how to fix it
};

/// Debian's path of DejaVu Sans (package fonts-dejavu-core), the font the plots are drawn with.
inline constexpr const char* kDebianDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// The plot font: `env_font` ($EUROSIM_FONT) when set and not empty, taken as given even when it is missing
/// (an explicit choice, reported when loaded); else `debian_path` when it exists; else the file fontconfig
/// has for `family` (another distribution's path), when fontconfig knows that family itself — its
/// substitute for a missing family is not taken, so the figures never silently change their font.
FontLookup find_font(const char* env_font, const std::string& debian_path, const std::string& family);

/// An immutable, thread-safe font (every query only reads the font file's bytes).
class Font {
 public:
  /// The search of find_font for this process: $EUROSIM_FONT, kDebianDejaVuSans, fontconfig's "DejaVu Sans".
  static FontLookup lookup();
  /// lookup()'s path, or kDebianDejaVuSans when nothing was found (loading it then names the problem).
  static std::string default_path();

  /// The font at `path`, read once per path and kept for the life of the process (so the pointer stays
  /// valid). nullptr and `error` naming the path and how to fix it when the file is missing or not a font;
  /// failures are not cached, so a font installed later is picked up.
  static const Font* cached(const std::string& path, std::string& error);

  /// `cached(lookup().path, error)`; when no font was found, `error` lists where it was looked for.
  static const Font* shared(std::string& error);

  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  float ascent(float size_px) const;      ///< above the baseline (px, positive)
  float descent(float size_px) const;     ///< below the baseline (px, positive)
  float cap_height(float size_px) const;  ///< height of "H" (px)
  /// Advance width of `text` at `size_px` (the em size, px), with kerning.
  float text_width(std::string_view text, float size_px) const;
  /// `text` rasterised with 1 px of empty border; ink never leaves the mask.
  TextMask rasterise(std::string_view text, float size_px) const;

 private:
  struct Impl;
  explicit Font(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Unicode code points of a UTF-8 string; an invalid byte becomes U+FFFD.
std::vector<std::uint32_t> decode_utf8(std::string_view text);

}  // namespace eurosim::plot
