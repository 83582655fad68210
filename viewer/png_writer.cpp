#include "png_writer.h"

#include <system_error>

#include <stb/stb_image_write.h>

namespace ts::viewer {

Status WritePng(const render::Image& image, const std::filesystem::path& path) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    return Status::InvalidArgument("cannot write an empty or inconsistent image");
  }
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return Status::IoError(path.parent_path().string() + ": " + ec.message());
  }
  if (stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0) {
    return Status::IoError(path.string() + ": cannot write the PNG");
  }
  return Status::Ok();
}

}  // namespace ts::viewer
