// The seed's own check of the smoke (section 5.3.2): distance markers every metre, seen through
// the smoke, fade as the computed visibility says. For markers on one wall seen from the eye, the
// optical depth tau of the sight line to each is computed here exactly (the synthetic smoke is
// uniform, or linear in height, which the slices' linear interpolation reproduces exactly); the
// picture's transmittance to a marker is measured as its contrast through the smoke over its
// contrast in the same scene with the smoke off (the lamps dimmed alike): the marker in front of
// the wall changes the picture by T times what it changes without smoke. The marker at the computed
// sight distance (tau = C = 3, the visibility factor) must show exp(-C) of its contrast, the
// nearest one in full view (8 m ahead; tau 2.3 to 2.6 here) exp(-tau), and one at 2.5 sight
// distances must not show.
//
// Tolerance: the measured T within a factor 1.4 of exp(-tau) (|ln T - (-tau)| < 0.34). What it
// allows for: the marble texture scales each slab's optical depth by 0.75..1.25 (seed section
// 5.3.2), only partly averaged over the 3 to 5 slabs of the sight line; the volume layer's 8-bit
// transmittance (1/255, 8 % of exp(-3)); the moving slice's share of the slab the eye stands in.
// Measured when it was written (T measured / expected): uniform, fast path 0.92-0.94, full quality
// 0.99; layered 0.76-0.77.
#include <cmath>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "synthetic_tunnel.h"
#include "ts/render/scene.h"
#include "ts/render/smoke_optics.h"
#include "ts/render/visibility_markers.h"

namespace ts::render {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr double kVisibilityFactor = 3.0;  // C, the server's default
constexpr double kTolerance = 0.34;         // ln 1.4

// Smoke as extinction K (1/m) at a height z (m): uniform, or linear in height.
using Extinction = std::function<double(double z)>;

class VisibilityCheckRenderTest : public testing::GlTest {
 protected:
  void Load(const Extinction& k) {
    const TemperatureGrid keyframe = testing::SyntheticKeyframe(
        [](glm::vec3) { return 45.0f; },  // warm smoke, far below the flame threshold
        [&](glm::vec3 p) { return static_cast<float>(k(p.z) / kLn10); });
    auto scene = Scene::Create(renderer(), testing::SyntheticTunnel());
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    scene_ = std::move(*scene);
    ASSERT_TRUE(scene_->SetKeyframes(keyframe, keyframe).ok());
    auto target = renderer().CreateTarget(kWidth, kHeight);
    ASSERT_TRUE(target.ok()) << target.status().ToString();
    target_ = std::move(*target);
    k_ = k;
  }
  Image Render(bool smoke, bool markers, Quality quality) {
    RenderOptions options;
    options.smoke = smoke;
    options.markers = markers;
    options.quality = quality;
    scene_->set_options(options);
    renderer().BindTarget(*target_);
    EXPECT_TRUE(scene_->Draw(camera_, static_cast<float>(kWidth) / kHeight, 0.0f, 600).ok());
    auto image = renderer().ReadPixels(*target_);
    return image.ok() ? *image : Image{};
  }
  // A point of the lower yellow band of the marker at `metre` on the y < 0 wall (metres that are
  // not multiples of 5: those are coloured otherwise).
  static glm::vec3 BandPoint(int metre) {
    return {static_cast<float>(metre), -(5.0f - kMarkerWallGapM), kMarkerCentreZM - 0.15f};
  }
  // tau along the straight sight line from the eye to `p`, by the midpoint rule in 400 steps.
  double OpticalDepthTo(const glm::vec3& p) const {
    const glm::dvec3 a(camera_.position()), b(p);
    const double length = glm::distance(a, b);
    constexpr int kSteps = 400;
    double tau = 0;
    for (int i = 0; i < kSteps; ++i) tau += k_(glm::mix(a, b, (i + 0.5) / kSteps).z);
    return tau * length / kSteps;
  }
  // Sum over R, G, B of |a - b| over the 3 x 3 pixels around where `p` projects.
  double Contrast(const Image& a, const Image& b, const glm::vec3& p) const {
    const glm::vec4 clip = camera_.Projection(static_cast<float>(kWidth) / kHeight) * camera_.View() * glm::vec4(p, 1);
    const int cx = static_cast<int>((0.5 + 0.5 * clip.x / clip.w) * kWidth);
    const int cy = static_cast<int>((0.5 - 0.5 * clip.y / clip.w) * kHeight);
    double sum = 0;
    for (int y = cy - 1; y <= cy + 1; ++y) {
      for (int x = cx - 1; x <= cx + 1; ++x) {
        const std::size_t at = (static_cast<std::size_t>(y) * kWidth + x) * 4;
        for (int c = 0; c < 3; ++c) sum += std::abs(int{a.rgba[at + c]} - int{b.rgba[at + c]});
      }
    }
    return sum;
  }
  // The marker metre (not a multiple of 5, at least 8 m ahead of the eye so that it is in view)
  // whose sight line's optical depth is nearest `tau`.
  int MarkerAtDepth(double tau) const {
    const int first = static_cast<int>(std::ceil(camera_.position().x)) + 8;
    int best = first;
    for (int m = first; m < 100; ++m) {
      if (m % 5 == 0) continue;
      if (std::abs(OpticalDepthTo(BandPoint(m)) - tau) < std::abs(OpticalDepthTo(BandPoint(best)) - tau)) best = m;
    }
    return best;
  }
  // Checks the markers nearest tau = C / 2 and C against exp(-tau), and that one at 2.5 C is hidden.
  void CheckMarkers(Quality quality) {
    const Image clear = Render(false, false, quality), clear_marked = Render(false, true, quality);
    const Image smoky = Render(true, false, quality), smoky_marked = Render(true, true, quality);
    for (double want_tau : {0.5 * kVisibilityFactor, kVisibilityFactor}) {
      const int metre = MarkerAtDepth(want_tau);
      const glm::vec3 p = BandPoint(metre);
      const double tau = OpticalDepthTo(p);
      const double without_smoke = Contrast(clear_marked, clear, p);
      ASSERT_GT(without_smoke, 9 * 100.0) << "the marker at " << metre << " m does not show in clear air: " << without_smoke;
      const double transmittance = Contrast(smoky_marked, smoky, p) / without_smoke;
      EXPECT_NEAR(std::log(std::max(transmittance, 1e-6)), -tau, kTolerance)
          << "marker at " << metre << " m: optical depth " << tau << ", expected T " << std::exp(-tau) << ", measured "
          << transmittance;
    }
    const glm::vec3 far = BandPoint(MarkerAtDepth(2.5 * kVisibilityFactor));
    EXPECT_LT(Contrast(smoky_marked, smoky, far), 9 * 3.0) << "a marker at 2.5 sight distances still shows";
  }

  Camera camera_ = Camera::LookingAt({10, 0, 1.7f}, {60, 0, 1.7f});
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<RenderTarget> target_;
  Extinction k_;
};

TEST_F(VisibilityCheckRenderTest, MarkersFadeAsComputedInUniformSmoke) {
  // K = 0.25/m: sight distance C / K = 12 m.
  Load([](double) { return 0.25; });
  CheckMarkers(Quality::kFast);
}

TEST_F(VisibilityCheckRenderTest, MarkersFadeAsComputedInUniformSmokeAtFullQuality) {
  Load([](double) { return 0.25; });
  CheckMarkers(Quality::kFull);
}

TEST_F(VisibilityCheckRenderTest, MarkersFadeAsComputedInLayeredSmoke) {
  // A layer thickening towards the ceiling, 0.05/m at the road to 0.65/m at 6 m, seen from 3 m up:
  // the sight lines to the markers (1.55 m) run down through it.
  camera_ = Camera::LookingAt({10, 0, 3.0f}, {60, 0, 2.0f});
  Load([](double z) { return 0.05 + 0.1 * z; });
  CheckMarkers(Quality::kFast);
}

}  // namespace
}  // namespace ts::render
