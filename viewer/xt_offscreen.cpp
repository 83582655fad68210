#include "xt_offscreen.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "history_plot.h"
#include "xt_font.h"
#include "xt_option.h"
#include "xt_place.h"
#include "xt_plot.h"
#include "xt_queries.h"
#include "xt_save.h"

namespace ts::viewer {
namespace {

render::PlotCanvas ErrorPanel(int width, int height, const render::BitmapFont& font, const std::string& text) {
  render::PlotCanvas canvas(width, height, plot_colours::kBackground);
  canvas.Text(font, {8, 8}, text, {255, 110, 110, 255});
  return canvas;
}

void Composite(render::Image& frame, const render::Image& panel, const PanelBox& box) {
  render::PlotCanvas canvas(std::move(frame));
  canvas.Blit(panel, static_cast<int>(box.x), static_cast<int>(box.y));
  frame = canvas.Take();
}

Status Answered(const Status& status, bool answered, const char* what) {
  if (!answered) return Status::Unavailable(fmt::format("no {} answer within {} s", what, kAnalysisTimeout.count()));
  return status;
}

}  // namespace

Status AddOffscreenFront(const Session& session, const ViewerOptions& options, double t_s, double camera_x_m,
                         render::Image& frame, std::ostream& report) {
  if (!options.front && !options.front_out) return Status::Ok();
  const FrontOption option = options.front.value_or(FrontOption{});
  AnalysisWorker worker(session.host, session.port, session.tls);
  const auto answer =
      worker.WaitForFront(worker.AskFront(FrontRequestOf(session.metadata.name, option)), kAnalysisTimeout);
  const Status status = Answered(answer ? answer->status : Status::Ok(), answer != nullptr, "front");
  const render::BitmapFont font = PanelFont(options.ui_scale);
  const AnalysisBoxes boxes = PlaceOffscreenAnalysis(frame.width, frame.height, true, options.history_out.has_value(),
                                                     options.ui_scale, options.panels);
  const int w = static_cast<int>(boxes.front.w), h = static_cast<int>(boxes.front.h);
  if (!status.ok()) {
    if (w > 0 && h > 0) Composite(frame, ErrorPanel(w, h, font, "front: " + status.message()).image(), boxes.front);
    report << "front: " << status.message() << "\n";
    return options.front_out ? status : Status::Ok();
  }
  const client::FrontResult& f = answer->result;
  auto speed = [](const std::optional<double>& v) { return v ? fmt::format("{:.2f} m/s", *v) : std::string("none"); };
  report << fmt::format("front {}: {} times x {} points along y {:.2f} z {:.2f} m; upstream {}, downstream {}\n",
                        XtTitle(f), f.times_s.size(), f.x_m.size(), f.y_m, f.z_m, speed(f.upstream_speed_m_s),
                        speed(f.downstream_speed_m_s));
  const XtMarks marks{t_s, camera_x_m};
  const render::FieldScale scale = XtFieldScale(f, TemperatureDisplayRange(session.metadata));
  if (w > 0 && h > 0) {
    const XtLayout layout = LayoutXtPanel(f, w, h, font);
    Composite(frame, MarkXtPanel(DrawXtPanel(f, layout, scale, font), layout, marks), boxes.front);
  }
  if (!options.front_out) return Status::Ok();
  // The saved panel at a size of its own, whatever the frame's.
  const int saved_w = static_cast<int>(std::lround(960 * options.ui_scale)),
            saved_h = static_cast<int>(std::lround(540 * options.ui_scale));
  const XtLayout layout = LayoutXtPanel(f, saved_w, saved_h, font);
  TS_RETURN_IF_ERROR(SaveFront(*options.front_out, f, session.metadata.ignition_s,
                               MarkXtPanel(DrawXtPanel(f, layout, scale, font), layout, marks)));
  report << fmt::format("front written: {}.png, {}.csv, {}-arrivals.csv\n", *options.front_out, *options.front_out,
                        *options.front_out);
  return Status::Ok();
}

Status AddOffscreenHistory(const Session& session, const ViewerOptions& options, const std::array<double, 3>& point_m,
                           double t_s, render::Image& frame, std::ostream& report) {
  if (!options.history_out) return Status::Ok();
  AnalysisWorker worker(session.host, session.port, session.tls);
  const auto answer =
      worker.WaitForHistory(worker.AskHistory(HistoryRequestAt(session.metadata.name, point_m)), kAnalysisTimeout);
  const Status status = Answered(answer ? answer->status : Status::Ok(), answer != nullptr, "history");
  const render::BitmapFont font = PanelFont(options.ui_scale);
  const bool front = options.front || options.front_out;
  const AnalysisBoxes boxes =
      PlaceOffscreenAnalysis(frame.width, frame.height, front, true, options.ui_scale, options.panels);
  const int w = static_cast<int>(boxes.history.w), h = static_cast<int>(boxes.history.h);
  if (!status.ok()) {
    if (w > 0 && h > 0) Composite(frame, ErrorPanel(w, h, font, "history: " + status.message()).image(), boxes.history);
    return status;
  }
  if (w > 0 && h > 0) Composite(frame, DrawHistoryPlot(answer->result, 0, point_m, t_s, w, h, font), boxes.history);
  TS_RETURN_IF_ERROR(SaveHistoryCsv(*options.history_out, answer->result, session.metadata.ignition_s));
  report << fmt::format("history at {:.3f},{:.3f},{:.3f}: {} times of {} fields written to {}\n", point_m[0],
                        point_m[1], point_m[2], answer->result.times_s.size(), answer->result.fields.size(),
                        *options.history_out);
  return Status::Ok();
}

}  // namespace ts::viewer
