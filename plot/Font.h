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

/// An immutable, thread-safe font (every query only reads the font file's bytes).
class Font {
 public:
  /// The path the plots use: the environment variable EUROSIM_FONT if set and not empty, else
  /// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (Debian package fonts-dejavu-core).
  static std::string default_path();

  /// The font at `path`, read once per path and kept for the life of the process (so the pointer stays
  /// valid). nullptr and `error` naming the path and how to fix it when the file is missing or not a font;
  /// failures are not cached, so a font installed later is picked up.
  static const Font* cached(const std::string& path, std::string& error);

  /// `cached(default_path(), error)`.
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
