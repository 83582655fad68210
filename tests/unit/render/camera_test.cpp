#include "ts/render/camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

namespace ts::render {
namespace {

void ExpectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-4f);
  EXPECT_NEAR(a.y, b.y, 1e-4f);
  EXPECT_NEAR(a.z, b.z, 1e-4f);
}

TEST(CameraTest, LookingAtPointsForwardAtTheTarget) {
  Camera camera = Camera::LookingAt({5, 0, 1.7f}, {105, 0, 1.7f});
  ExpectNear(camera.Forward(), {1, 0, 0});
}

TEST(CameraTest, TargetProjectsToTheCentreOfTheView) {
  Camera camera = Camera::LookingAt({5, 1, 2}, {50, -3, 4});
  glm::vec4 clip = camera.Projection(16.0f / 9.0f) * camera.View() * glm::vec4(50, -3, 4, 1);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-4f);
  EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-4f);
  EXPECT_GT(clip.w, 0.0f);  // in front of the camera
}

TEST(CameraTest, MoveForwardStaysAtTheSameHeight) {
  Camera camera = Camera::LookingAt({0, 0, 2}, {10, 0, 12});  // looking 45 degrees up
  camera.MoveForward(10);
  ExpectNear(camera.position(), {10, 0, 2});
}

TEST(CameraTest, TurnWithPositiveAngleTurnsLeft) {
  Camera camera = Camera::LookingAt({0, 0, 0}, {1, 0, 0});
  camera.Turn(glm::half_pi<float>());
  ExpectNear(camera.Forward(), {0, 1, 0});  // +y is to the left of +x when z is up
}

TEST(CameraTest, MoveUpRaisesTheEye) {
  Camera camera = Camera::LookingAt({0, 0, 1}, {1, 0, 1});
  camera.MoveUp(2.5f);
  ExpectNear(camera.position(), {0, 0, 3.5f});
}

}  // namespace
}  // namespace ts::render
