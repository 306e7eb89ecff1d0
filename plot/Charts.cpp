#include "plot/Charts.h"

#include "core/common/AtomicFile.h"

namespace eurosim::plot {

std::string write_png(const std::string& path, const Canvas& canvas) {
  const std::string png = canvas.encode_png();
  if (png.empty()) return path + ": cannot encode the PNG";
  const WriteResult result = write_file_atomically(path, png);
  return result.ok ? std::string() : result.error;
}

}  // namespace eurosim::plot
