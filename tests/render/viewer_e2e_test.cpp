// End to end: a real SQLite database made from the Memorial Tunnel sample, the real
// tunnelsight-server on 127.0.0.1:0, and the real tunnelsight-viewer rendering offscreen PNGs that
// are read back and measured.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "panel_layout.h"
#include "png_image.h"
#include "viewer_run.h"
#include "ts/render/camera.h"
#include "ts/client/client.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/certificate.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::ChildProcess;
using viewer::testing::Png;
using viewer::testing::ReadPng;
using viewer::testing::ViewerRun;

constexpr const char* kExperiment = "memorial-615b";
constexpr double kHotTime = 1200;  // the fire near 100 MW, fans pushing the smoke to +x
constexpr float kFireX = 616.65f;

class ViewerEndToEndTest : public ::testing::Test {
 protected:
  // A database at `db` holding the sample experiment.
  static void ImportSample(const fs::path& db) {
    auto experiment = import::ReadBundle(fs::path(TS_SAMPLES_DIR) / kExperiment);
    ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
    auto store = store::ExperimentStore::Open(db);
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    Status imported = (*store)->Import(*experiment);
    ASSERT_TRUE(imported.ok()) << imported.ToString();
  }

  static void SetUpTestSuite() {
    temp_ = new testing::TempDir("viewer-e2e");
    ImportSample(temp_->path() / "tunnelsight.db");
    if (HasFatalFailure()) return;
    auto server = testing::StartServer(TS_SERVER_BIN, {"--db", (temp_->path() / "tunnelsight.db").string()},
                                       ServerLog(), 20s);
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = server->process.release();
    address_ = new std::string(server->Address());
  }

  static void TearDownTestSuite() {
    if (server_ != nullptr) {
      auto code = server_->Terminate(10s);
      EXPECT_TRUE(code.ok()) << code.status().ToString();
      if (code.ok()) {
        EXPECT_EQ(*code, 0) << testing::ReadAll(ServerLog());
      }
      delete server_;
      server_ = nullptr;
    }
    delete temp_;  // removes the directory
    temp_ = nullptr;
    delete address_;
    address_ = nullptr;
  }

  void SetUp() override {
    ASSERT_NE(server_, nullptr) << "the server did not start";
    ASSERT_NE(address_, nullptr);
  }

  // The server's stderr (its request log), kept in a file so that nothing has to drain it.
  static fs::path ServerLog() { return temp_->path() / "server-stderr.txt"; }

  static ViewerRun RunViewer(std::vector<std::string> args, const std::vector<std::string>& env_drop = {}) {
    args.insert(args.begin(), TS_VIEWER_BIN);
    return viewer::testing::RunViewerBinary(std::move(args), env_drop);
  }

  // Renders the hot phase offscreen from `camera` looking at `look_at` and reads the PNG back.
  static Result<Png> Frame(const std::string& name, double time_s, const std::string& camera,
                           const std::string& look_at, const std::vector<std::string>& more = {}) {
    const fs::path out = temp_->path() / (name + ".png");
    std::vector<std::string> args = {"--server", *address_, "--experiment", kExperiment, "--offscreen", "--size",
                                     "640x360", "--time", std::to_string(time_s), "--camera", camera, "--look-at",
                                     look_at, "--out", out.string()};
    args.insert(args.end(), more.begin(), more.end());
    ViewerRun run = RunViewer(args);
    if (run.exit_code != 0) {
      return Status::Internal("viewer exit " + std::to_string(run.exit_code) + ": " + run.output);
    }
    if (run.output.find(out.string()) == std::string::npos) {
      return Status::Internal("viewer did not print " + out.string() + ": " + run.output);
    }
    return ReadPng(out);
  }

  static inline testing::TempDir* temp_ = nullptr;
  static inline ChildProcess* server_ = nullptr;
  static inline std::string* address_ = nullptr;
};

TEST_F(ViewerEndToEndTest, OffscreenFrameIsNotUniform) {
  const fs::path out = temp_->path() / "tmp.png";
  ViewerRun run = RunViewer({"--server", *address_, "--offscreen", "--size", "640x360", "--time", "1200", "--out",
                             out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(out.string()), std::string::npos) << run.output;
  auto png = ReadPng(out);
  ASSERT_TRUE(png.ok()) << png.status().ToString();
  EXPECT_EQ(png->width, 640);
  EXPECT_EQ(png->height, 360);
  EXPECT_GT(png->DistinctColours(), 500u);
}

TEST_F(ViewerEndToEndTest, SmokeNearTheFireDiffersFromTheUpstreamPortal) {
  // In the hot smoke 60 m downstream of the fire, looking downstream; and at the upstream portal,
  // looking out of the tunnel, away from the fire. Each view at the hot time and at the record's
  // start, so that what changes in a view is the smoke alone, not the geometry. (Closer to the
  // fire the fire's glow on the walls beside it changes the picture even without any smoke, so
  // that view could not tell a missing smoke layer.)
  const std::string near_eye = std::to_string(kFireX + 60) + ",0,1.7";
  const std::string near_target = std::to_string(kFireX + 200) + ",0,1.7";
  auto near_hot = Frame("near-hot", kHotTime, near_eye, near_target);
  auto near_cold = Frame("near-cold", 0, near_eye, near_target);
  auto portal_hot = Frame("portal-hot", kHotTime, "5,0,1.7", "-100,0,1.7");
  auto portal_cold = Frame("portal-cold", 0, "5,0,1.7", "-100,0,1.7");
  ASSERT_TRUE(near_hot.ok()) << near_hot.status().ToString();
  ASSERT_TRUE(near_cold.ok()) << near_cold.status().ToString();
  ASSERT_TRUE(portal_hot.ok()) << portal_hot.status().ToString();
  ASSERT_TRUE(portal_cold.ok()) << portal_cold.status().ToString();

  const glm::dvec3 near = near_hot->CentreMean();
  const glm::dvec3 portal = portal_hot->CentreMean();
  auto show = [](const glm::dvec3& c) {
    return "rgb " + std::to_string(c.r) + " " + std::to_string(c.g) + " " + std::to_string(c.b);
  };
  // The hot gas downstream of the fire (250 to 560 degC there at t = 1200 s) fills the view.
  EXPECT_GT(glm::length(near - near_cold->CentreMean()), 40.0) << show(near) << " vs " << show(near_cold->CentreMean());
  // Upstream the air stays at ambient: the portal view does not change.
  EXPECT_LT(glm::length(portal - portal_cold->CentreMean()), 3.0) << show(portal) << " vs "
                                                                  << show(portal_cold->CentreMean());
  // The server's extinction there is about 2/m (sight under 2 m): the smoke is drawn grey by its
  // optical density, dense smoke near black (seed section 5.3.8), so the view is darker than the
  // cold one, not a warm haze (issue 16). The flames beyond are hidden by it, as Beer-Lambert says.
  const glm::dvec3 cold = near_cold->CentreMean();
  EXPECT_LT(near.r + near.g + near.b, 0.5 * (cold.r + cold.g + cold.b)) << show(near) << " vs " << show(cold);
  EXPECT_GT(glm::length(near - portal), 40.0) << show(near) << " vs " << show(portal);
}

TEST_F(ViewerEndToEndTest, CrossSectionShowsTheFieldOnItsColourScale) {
  // At the record's start the air is at ambient everywhere: a plane across the tunnel 3 m ahead
  // fills the view in the colour of the low end of each scale (seed 5.3.8): temperature blue
  // (hue 240), CO2 green (hue 120). Without the section the same view is the grey tunnel.
  const std::vector<std::string> temperature = {"--section", "x=103,temperature"};
  const std::vector<std::string> co2 = {"--section", "x=103,co2"};
  auto plain = Frame("section-none", 0, "100,0,1.7", "110,0,1.7");
  auto hot_scale = Frame("section-temperature", 0, "100,0,1.7", "110,0,1.7", temperature);
  auto gas_scale = Frame("section-co2", 0, "100,0,1.7", "110,0,1.7", co2);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  ASSERT_TRUE(hot_scale.ok()) << hot_scale.status().ToString();
  ASSERT_TRUE(gas_scale.ok()) << gas_scale.status().ToString();
  const glm::dvec3 t = hot_scale->CentreMean(), g = gas_scale->CentreMean(), n = plain->CentreMean();
  EXPECT_GT(t.b, 180.0) << t.r << " " << t.g << " " << t.b;
  EXPECT_LT(std::max(t.r, t.g), 60.0) << t.r << " " << t.g << " " << t.b;
  EXPECT_GT(g.g, 180.0) << g.r << " " << g.g << " " << g.b;
  EXPECT_LT(std::max(g.r, g.b), 60.0) << g.r << " " << g.g << " " << g.b;
  EXPECT_GT(glm::length(t - n), 100.0) << n.r << " " << n.g << " " << n.b;
}

TEST_F(ViewerEndToEndTest, ViewerReachesATlsServerWithItsCertificateAndSaysWhenTlsIsMissing) {
  auto cert = testing::MakeCertificate(temp_->path(), "viewer-tls");
  ASSERT_TRUE(cert);
  // A database of its own: the suite's server holds its database's lock (docs/store.md, "Servers").
  const fs::path db = temp_->path() / "tls.db";
  ImportSample(db);
  ASSERT_FALSE(HasFatalFailure());
  auto tls_server = testing::StartServer(TS_SERVER_BIN,
                                         {"--db", db.string(), "--tls-cert",
                                          cert->cert.string(), "--tls-key", cert->key.string()},
                                         temp_->path() / "tls-server-stderr.txt", 20s);
  ASSERT_TRUE(tls_server.ok()) << tls_server.status().ToString();
  const fs::path out = temp_->path() / "tls.png";
  ViewerRun over_tls = RunViewer({"--server", tls_server->Address(), "--tls-ca", cert->cert.string(), "--offscreen",
                                  "--size", "160x90", "--time", "600", "--out", out.string()});
  EXPECT_EQ(over_tls.exit_code, 0) << over_tls.output;
  EXPECT_TRUE(ReadPng(out).ok());
  ViewerRun plain = RunViewer({"--server", tls_server->Address(), "--offscreen", "--size", "160x90", "--out",
                               (temp_->path() / "plain.png").string()});
  EXPECT_NE(plain.exit_code, 0);
  EXPECT_NE(plain.output.find("speaks TLS"), std::string::npos) << plain.output;
}

TEST_F(ViewerEndToEndTest, WithoutDisplayRendersOffscreenAnyway) {
  const fs::path out = temp_->path() / "no-display.png";
  ViewerRun run = RunViewer({"--server", *address_, "--time", "600", "--size", "320x180", "--out", out.string()},
                            {"DISPLAY", "WAYLAND_DISPLAY"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("no display: rendering offscreen to " + out.string()), std::string::npos) << run.output;
  auto png = ReadPng(out);
  ASSERT_TRUE(png.ok()) << png.status().ToString();
  EXPECT_EQ(png->width, 320);
  EXPECT_GT(png->DistinctColours(), 100u);
}

TEST_F(ViewerEndToEndTest, UnknownExperimentFailsWithOneLine) {
  ViewerRun run = RunViewer({"--server", *address_, "--experiment", "no-such-tunnel", "--offscreen", "--out",
                             (temp_->path() / "never.png").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("no-such-tunnel"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find('\n'), run.output.size() - 1) << run.output;
  EXPECT_FALSE(fs::exists(temp_->path() / "never.png"));
}

TEST_F(ViewerEndToEndTest, UnreachableServerFailsWithOneLine) {
  ViewerRun run = RunViewer({"--server", "127.0.0.1:" + std::to_string(testing::UnusedPort()), "--offscreen"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output.find('\n'), run.output.size() - 1) << run.output;
}

TEST_F(ViewerEndToEndTest, UnknownFlagIsOneLineWithoutTheUsage) {
  ViewerRun run = RunViewer({"--server", *address_, "--fly"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--fly"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("usage: tunnelsight-viewer"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find('\n'), run.output.size() - 1) << run.output;
  ViewerRun section = RunViewer({"--server", *address_, "--section", "q=1"});
  EXPECT_EQ(section.exit_code, 2);
  EXPECT_NE(section.output.find("--section: 'q=1'"), std::string::npos) << section.output;
  EXPECT_EQ(section.output.find('\n'), section.output.size() - 1) << section.output;
}

TEST_F(ViewerEndToEndTest, RangesOfTheExperimentAreOneLineErrorsOffscreen) {
  // Memorial: 853 m long; told once the metadata has arrived, before any frame is drawn.
  const fs::path out = temp_->path() / "never-range.png";
  ViewerRun section = RunViewer({"--server", *address_, "--experiment", kExperiment, "--offscreen", "--section",
                                 "x=3000", "--out", out.string()});
  EXPECT_EQ(section.exit_code, 2);
  EXPECT_NE(section.output.find("--section x=3000: outside memorial-615b's tunnel, x from 0 to 853"),
            std::string::npos)
      << section.output;
  EXPECT_EQ(section.output.find('\n'), section.output.size() - 1) << section.output;
  ViewerRun time = RunViewer({"--server", *address_, "--experiment", kExperiment, "--offscreen", "--time", "100000",
                              "--out", out.string()});
  EXPECT_EQ(time.exit_code, 2);
  EXPECT_NE(time.output.find("--time 100000: outside memorial-615b's record, "), std::string::npos) << time.output;
  EXPECT_EQ(time.output.find('\n'), time.output.size() - 1) << time.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ViewerEndToEndTest, ALeadGivenATimeShowsThatTime) {
  // A fresh session's clock starts at 0: the lead's --time must move it, and the frame must be the
  // one a plain --time draws (the smoke at the hot time, not the clear start).
  const std::string eye = std::to_string(kFireX + 60) + ",0,1.7", target = std::to_string(kFireX + 200) + ",0,1.7";
  auto plain = Frame("plain-hot", kHotTime, eye, target);
  auto lead = Frame("lead-hot", kHotTime, eye, target, {"--session", "lead-time-test", "--lead"});
  auto cold = Frame("plain-cold", 0, eye, target);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  ASSERT_TRUE(lead.ok()) << lead.status().ToString();
  ASSERT_TRUE(cold.ok()) << cold.status().ToString();
  const double to_plain = glm::length(lead->CentreMean() - plain->CentreMean());
  const double hot_to_cold = glm::length(plain->CentreMean() - cold->CentreMean());
  EXPECT_GT(hot_to_cold, 10.0);  // the test can tell the two times apart
  EXPECT_LT(to_plain, 0.1 * hot_to_cold);
}

TEST_F(ViewerEndToEndTest, PanelsAt800x450CoverOnlyTheirColumnsAndStrip) {
  // The same frame with and without the window's panels (--panels): the picture's middle, between
  // the layout's columns and above its timeline strip, is the scene's own; each column and the
  // strip hold a panel. Early in the fire (t = 120 s), so that the lit tunnel behind the panels is
  // not the near-black of dense smoke, as dark as a panel's background.
  const int w = 800, h = 450;
  auto render = [&](const std::string& name, std::vector<std::string> more) {
    const fs::path out = temp_->path() / (name + ".png");
    std::vector<std::string> args = {"--server", *address_, "--experiment", kExperiment, "--offscreen", "--size",
                                     "800x450", "--time", "120", "--camera", std::to_string(kFireX + 60) + ",0,1.7",
                                     "--look-at", std::to_string(kFireX - 100) + ",0,3", "--out", out.string()};
    args.insert(args.end(), more.begin(), more.end());
    ViewerRun run = RunViewer(args);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return ReadPng(out);
  };
  auto bare = render("bare-800", {});
  auto panels = render("panels-800", {"--panels"});
  ASSERT_TRUE(bare.ok()) << bare.status().ToString();
  ASSERT_TRUE(panels.ok()) << panels.status().ToString();
  ASSERT_EQ(panels->width, w);
  ASSERT_EQ(panels->height, h);
  const viewer::PanelLayout layout = viewer::LayoutPanels(static_cast<float>(w), static_cast<float>(h), 1.0f);
  // Mean absolute difference of the two frames over a box of the layout.
  auto differs = [&](const viewer::PanelBox& box) {
    double sum = 0;
    int n = 0;
    for (int y = static_cast<int>(box.y); y < static_cast<int>(box.y + box.h); ++y) {
      for (int x = static_cast<int>(box.x); x < static_cast<int>(box.x + box.w); ++x) {
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3 + c;
          sum += std::abs(static_cast<int>(bare->rgb[i]) - static_cast<int>(panels->rgb[i]));
          ++n;
        }
      }
    }
    return n > 0 ? sum / n : 0.0;
  };
  const float middle_x = layout.status.x + layout.status.w + layout.gap;
  const viewer::PanelBox middle{middle_x, 0, layout.right.x - layout.gap - middle_x, layout.timeline.y - layout.gap};
  ASSERT_GT(middle.w, 100);
  EXPECT_LT(differs(middle), 0.5);
  // The status panel's top, the right column's top (the effects panel's title at least) and the
  // timeline strip.
  EXPECT_GT(differs({layout.status.x, layout.status.y, layout.status.w, 60}), 10.0);
  EXPECT_GT(differs({layout.right.x + 0.5f * layout.right.w, layout.right.y, 0.5f * layout.right.w, 18}), 10.0);
  EXPECT_GT(differs(layout.timeline), 10.0);
}

TEST_F(ViewerEndToEndTest, ClickSendsTheVisibilityRequestThroughThatPixel) {
  // A point ahead and off to the left and above; the click lands on its pixel, so the request
  // must leave the eye in its direction.
  const glm::vec3 eye(100, 0, 1.7f), target(200, 0, 1.7f), aim(130, 2, 3);
  render::Camera camera = render::Camera::LookingAt(eye, target);
  camera.set_clip(0.1f, 1280.1f);
  const int w = 640, h = 360;
  const glm::vec4 clip = camera.Projection(float(w) / h) * camera.View() * glm::vec4(aim, 1);
  const double px = (clip.x / clip.w * 0.5 + 0.5) * w, py = (0.5 - clip.y / clip.w * 0.5) * h;
  ViewerRun run = RunViewer({"--server", *address_, "--experiment", kExperiment, "--offscreen", "--size", "640x360",
                             "--time", "1200", "--camera", "100,0,1.7", "--look-at", "200,0,1.7", "--out",
                             (temp_->path() / "click.png").string(), "--click",
                             std::to_string(px) + "," + std::to_string(py)});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  glm::dvec3 from, d, end;
  double t = 0, distance = 0;
  char reason[32] = {};
  const std::size_t at = run.output.find(": from ");
  ASSERT_NE(at, std::string::npos) << run.output;
  ASSERT_EQ(std::sscanf(run.output.c_str() + at, ": from %lf,%lf,%lf direction %lf,%lf,%lf t=%lf: %lf m (%31[a-z]) end %lf,%lf,%lf",
                        &from.x, &from.y, &from.z, &d.x, &d.y, &d.z, &t, &distance, reason, &end.x, &end.y, &end.z),
            12)
      << run.output;
  const glm::dvec3 expected = glm::normalize(glm::dvec3(aim) - glm::dvec3(eye));
  EXPECT_LT(glm::length(from - glm::dvec3(eye)), 1e-4) << run.output;
  EXPECT_LT(glm::length(d - expected), 1e-3) << run.output;
  EXPECT_EQ(t, 1200);
  // The server's answer lies on that ray (a full-scale experiment: distance in the tunnel's metres).
  EXPECT_GT(distance, 0);
  EXPECT_LT(glm::length(end - (from + distance * d)), 0.05) << run.output;
}

TEST_F(ViewerEndToEndTest, OffscreenTourBecomesAnMp4WithEveryFrame) {
  const fs::path tour = temp_->path() / "tour.json";
  {
    std::ofstream out(tour);
    out << R"({"fps": 10, "keyframes": [
      {"at_s": 0, "t_s": 900, "position": [20, 0, 1.7], "look_at": [120, 0, 1.7]},
      {"at_s": 1, "t_s": 1000, "position": [60, 1, 2.0], "look_at": [160, 0, 1.7]},
      {"at_s": 2, "t_s": 1100, "position": [100, 0, 1.7], "look_at": [200, 0, 1.7]}]})";
  }
  const fs::path movie = temp_->path() / "tour.mp4";
  ViewerRun run = RunViewer({"--server", *address_, "--experiment", kExperiment, "--offscreen", "--size", "320x240",
                             "--tour", tour.string(), "--record", movie.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("frame 21/21 (100%)"), std::string::npos) << run.output;
  auto probe = ChildProcess::Start({"/usr/bin/env", "ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                    "-show_entries", "stream=nb_read_frames,width,height", "-of", "csv=p=0",
                                    movie.string()},
                                   {.env = ChildProcess::Environment(), .stderr_file = {}});
  ASSERT_TRUE(probe.ok()) << probe.status().ToString();
  auto code = (*probe)->Wait(60s);
  ASSERT_TRUE(code.ok());
  EXPECT_EQ(*code, 0) << (*probe)->output();
  EXPECT_EQ((*probe)->output(), "320,240,21\n");
}

TEST_F(ViewerEndToEndTest, BadTourIsOneLineNamingTheField) {
  const fs::path tour = temp_->path() / "bad-tour.json";
  {
    std::ofstream out(tour);
    out << R"({"fps": 30, "keyframes": [{"at_s": 0, "t_s": 0, "position": [1, 0], "look_at": [2, 0, 1]}]})";
  }
  ViewerRun run = RunViewer({"--server", *address_, "--offscreen", "--tour", tour.string(), "--record",
                             (temp_->path() / "never.mp4").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("bad-tour.json: keyframes[0].position"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(temp_->path() / "never.mp4"));
}

TEST_F(ViewerEndToEndTest, BenchmarkEndsWithTheFrameTimeLine) {
  ViewerRun run = RunViewer({"--server", *address_, "--experiment", kExperiment, "--benchmark", "--size", "160x90"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string out = run.output;
  const std::size_t last = out.rfind('\n', out.size() - 2);
  const std::string line = out.substr(last == std::string::npos ? 0 : last + 1);
  double mean = 0, p50 = 0, p99 = 0, fps = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "frame_ms mean=%lf p50=%lf p99=%lf fps=%lf", &mean, &p50, &p99, &fps), 4) << out;
  ASSERT_GT(mean, 0);
  EXPECT_LE(p50, p99);
  // The line prints mean to 0.005 ms and fps to 0.05: at a short frame time the mean's rounding
  // alone moves 1000/mean by 1000 * 0.005 / mean^2.
  const double rounding = 1000.0 * 0.005 / ((mean - 0.005) * mean) + 0.05;
  EXPECT_NEAR(fps, 1000.0 / mean, rounding + 1e-9);
}

}  // namespace
}  // namespace ts
