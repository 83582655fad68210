// tunnelsight-image-diff A.png B.png [WHERE.png]: how far two renders of the same frame differ, for
// the speed against error table of docs/bench/viewer-frame-rate.md. Prints one line:
//   diff mean=M max=X over4=P% over16=Q%
// M and X in 8-bit levels over the RGB channels of every pixel, P and Q the share of pixels whose
// largest channel difference exceeds 4 and 16 levels. Exit 1 when either file cannot be read or
// their sizes differ, saying which. WHERE.png, when given, shows where: each pixel's largest channel
// difference times 8, in grey (so 32 levels and more are white).
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <vector>

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: tunnelsight-image-diff A.png B.png [WHERE.png]\n");
    return 2;
  }
  int w[2] = {0, 0}, h[2] = {0, 0}, n = 0;
  unsigned char* px[2] = {nullptr, nullptr};
  for (int i = 0; i < 2; ++i) {
    px[i] = stbi_load(argv[1 + i], &w[i], &h[i], &n, 3);
    if (px[i] == nullptr) {
      std::fprintf(stderr, "tunnelsight-image-diff: %s: %s\n", argv[1 + i], stbi_failure_reason());
      return 1;
    }
  }
  if (w[0] != w[1] || h[0] != h[1]) {
    std::fprintf(stderr, "tunnelsight-image-diff: %s is %dx%d, %s is %dx%d\n", argv[1], w[0], h[0], argv[2], w[1],
                 h[1]);
    return 1;
  }
  const long pixels = static_cast<long>(w[0]) * h[0];
  double sum = 0;
  int max = 0;
  long over4 = 0, over16 = 0;
  std::vector<unsigned char> where(static_cast<std::size_t>(pixels));
  for (long p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(px[0][p * 3 + c] - px[1][p * 3 + c]);
      sum += d;
      worst = std::max(worst, d);
    }
    max = std::max(max, worst);
    where[static_cast<std::size_t>(p)] = static_cast<unsigned char>(std::min(255, worst * 8));
    over4 += worst > 4;
    over16 += worst > 16;
  }
  std::printf("diff mean=%.3f max=%d over4=%.2f%% over16=%.2f%%\n", sum / (3.0 * pixels), max,
              100.0 * over4 / pixels, 100.0 * over16 / pixels);
  if (argc == 4 && stbi_write_png(argv[3], w[0], h[0], 1, where.data(), w[0]) == 0) {
    std::fprintf(stderr, "tunnelsight-image-diff: cannot write %s\n", argv[3]);
    return 1;
  }
  stbi_image_free(px[0]);
  stbi_image_free(px[1]);
  return 0;
}
