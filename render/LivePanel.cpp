// The Live tab: the telemetry link, recording, replay, and the robots the link or the replay shows.
#include "render/WorkbenchWindow.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/AtomicFile.h"
#include "render/Plots.h"
#include "render/Widgets.h"
#include "render/WorkbenchUi.h"

namespace eurosim::render {
namespace {

/// Signals over time of a live link or a replay: what the plots show and how the selection changes.
struct SignalPlots {
  const char* id = "";                              ///< "live" or "replay": keeps both sections' widgets apart
  const std::vector<telemetry::SignalSeries>* series = nullptr;
  std::function<std::vector<std::string>()> available;  ///< asked only while the list is open
  std::function<bool(const std::string&, std::string&)> set;
  std::function<std::string()> csv;
  double t0_s = 0.0;                                ///< x = receive time − t0
  std::pair<double, double> x_span;                 ///< the shared time axis, in x
  std::optional<double> cursor_x;
  chart::AxisTitle x_title{"time", "s"};
  std::string* csv_path = nullptr;
  chart::XView* view = nullptr;                     ///< zoom/pan shared by the charts (null: none)
  /// With `revision` (non-zero: the series change only when it does), the charts are kept there between
  /// frames; without, they are built every frame (a live link's series grow every frame).
  SignalCharts* cache = nullptr;
  std::uint64_t revision = 0;
};

/// One chart per series, x relative to `t0_s`; from `cache` while the revision and t0 are those it was
/// built from.
const std::vector<std::vector<chart::Series>>& signal_charts(const SignalPlots& p, SignalCharts& cache) {
  if (p.revision != 0 && cache.revision == p.revision && cache.t0_s == p.t0_s && cache.charts.size() == p.series->size()) {
    return cache.charts;
  }
  cache.revision = p.revision;
  cache.t0_s = p.t0_s;
  cache.charts.clear();
  int k = 0;
  for (const telemetry::SignalSeries& s : *p.series) {
    chart::Series line{s.ref.name(), {}, s.value, {}, {}, chart::palette(k++), 1.5};
    line.x.reserve(s.t_s.size());
    for (double t : s.t_s) line.x.push_back(t - p.t0_s);
    cache.charts.emplace_back();
    cache.charts.back().push_back(std::move(line));
  }
  return cache.charts;
}

/// The "add a signal" list, Clear, one chart per signal stacked on one time axis, the CSV export.
void signal_plots(const SignalPlots& p, workbench::WorkbenchModel& model) {
  ImGui::PushID(p.id);
  ImGui::SetNextItemWidth(260);
  if (ImGui::BeginCombo("##addsignal", "add a signal to plot")) {
    for (const std::string& name : p.available()) {
      if (!ImGui::Selectable(name.c_str())) continue;
      std::string names;
      for (const telemetry::SignalSeries& s : *p.series) names += s.ref.name() + ",";
      std::string error;
      if (!p.set(names + name, error)) model.report(true, error);
    }
    ImGui::EndCombo();
  }
  if (!p.series->empty()) {
    ImGui::SameLine();
    std::string error;
    const bool clear = ImGui::Button("Clear##signals");
    SignalCharts scratch;
    const std::vector<std::vector<chart::Series>>& charts = signal_charts(p, p.cache != nullptr ? *p.cache : scratch);
    for (std::size_t k = 0; k < charts.size(); ++k) {
      const std::string id = "signal " + std::to_string(k);
      const std::string name = (*p.series)[k].ref.name();
      line_chart(id.c_str(), charts[k], 110.0f, p.x_title, {name, ""}, p.x_span, p.cursor_x, p.view);
    }
    ImGui::SetNextItemWidth(240);
    ImGui::InputText("##signalscsv", p.csv_path);
    ImGui::SameLine();
    if (ImGui::Button("Export CSV")) {
      const WriteResult w = write_file_atomically(*p.csv_path, p.csv());
      model.report(!w.ok, w.ok ? "wrote " + *p.csv_path : w.error);
    }
    // After the charts: the series they drew from stay alive through this frame.
    if (clear) p.set("", error);
  }
  ImGui::PopID();
}

/// A live link's signals: the last kLiveWindowS following now, or all of the view's history.
void live_signals(workbench::LiveView& live, bool& all_history, std::string& csv_path, workbench::WorkbenchModel& model) {
  constexpr double kLiveWindowS = 30.0;
  ImGui::TextUnformatted("signals:");
  ImGui::SameLine();
  int all = all_history ? 1 : 0;
  ImGui::RadioButton("last 30 s", &all, 0);
  ImGui::SameLine();
  ImGui::RadioButton("all history", &all, 1);
  all_history = all == 1;
  // Time before now; never wider than the history (a link open for 5 s fills the axis with those 5 s).
  const double now = live.now();
  const double kept = live.history().empty() ? 0.0 : now - live.history().front().rx_s;
  const double from = -std::max(1.0, all_history ? kept : std::min(kLiveWindowS, kept));
  SignalPlots p;
  p.id = "live";
  p.series = &live.signals();
  p.available = [&] { return live.available_signals(); };
  p.set = [&](const std::string& names, std::string& error) { return live.set_signals(names, error); };
  p.csv = [&] { return live.signals_csv(); };
  p.t0_s = now;
  p.x_span = {from, 0.0};
  p.x_title = {"time before now", "s"};
  p.csv_path = &csv_path;
  signal_plots(p, model);
}

/// The replay's events as ticks in a strip under the time slider (call it right after the slider): each
/// where the slider's grab stands at the event's time, coloured by kind (chart::palette in the order the
/// kinds first appear). Hovering names the events under the pointer; a click seeks to the nearest.
void replay_markers(workbench::ReplaySession& r) {
  constexpr float kStripHeight = 8.0f;  // [Units: px]
  constexpr float kReach = 4.0f;        // how near the pointer an event is "under" it [Units: px]
  // The grab's centre travels from 2 px plus half a grab inside the slider's frame to as far from its end
  // (ImGui's SliderBehavior for a float slider).
  const float grab = ImGui::GetStyle().GrabMinSize;
  const float x0 = std::round(ImGui::GetItemRectMin().x + 2 + grab / 2);
  const float x1 = std::round(ImGui::GetItemRectMax().x - 2 - grab / 2);
  const double span = r.end_s() - r.start_s();
  if (r.events().empty() || x1 - x0 < 10 || !(span > 0)) return;
  ImGui::SetCursorScreenPos(ImVec2(x0, ImGui::GetCursorScreenPos().y));
  ImGui::InvisibleButton("##replaymarkers", ImVec2(x1 - x0, kStripHeight));
  const float y0 = ImGui::GetItemRectMin().y;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  dl.AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y0 + kStripHeight), packed_abgr(chart_theme::kPlotBackground));
  std::vector<std::string> kinds;
  const float mouse_x = ImGui::GetIO().MousePos.x;
  std::string under;
  std::optional<std::size_t> nearest;
  for (std::size_t i = 0; i < r.events().size(); ++i) {
    const workbench::ReplayEvent& e = r.events()[i];
    const auto kind = static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), e.kind) - kinds.begin());
    if (kind == kinds.size()) kinds.push_back(e.kind);
    const float x = std::min(x1 - 2, std::floor(x0 + static_cast<float>(std::clamp((e.t_s - r.start_s()) / span, 0.0, 1.0)) * (x1 - x0)));
    dl.AddRectFilled(ImVec2(x, y0), ImVec2(x + 2, y0 + kStripHeight), packed_abgr(to_rgba(chart::palette(kind))));
    if (std::abs(x + 1 - mouse_x) > kReach) continue;
    under += num(e.t_s - r.start_s(), 2) + " s  " + e.robot + "  " + e.kind + "  " + e.detail + "\n";
    const auto distance = [&](std::size_t j) {
      return std::abs(x0 + static_cast<float>((r.events()[j].t_s - r.start_s()) / span) * (x1 - x0) - mouse_x);
    };
    if (!nearest || distance(i) < distance(*nearest)) nearest = i;
  }
  if (!ImGui::IsItemHovered() || !nearest) return;
  ImGui::SetTooltip("%s(click to go there)", under.c_str());
  if (ImGui::IsItemClicked()) r.seek_event(*nearest);
}

}  // namespace

void WorkbenchWindow::live_tab() {
  Ui& u = *ui_;
  using Mode = workbench::WorkbenchModel::BoardMode;
  int mode = static_cast<int>(model_.board_mode);
  ImGui::TextUnformatted("board shows:");
  ImGui::SameLine();
  ImGui::RadioButton("match", &mode, 0);
  ImGui::SameLine();
  if (model_.live()) {
    ImGui::RadioButton("live", &mode, 1);
    ImGui::SameLine();
  }
  if (model_.replay()) ImGui::RadioButton("replay", &mode, 2);
  model_.board_mode = static_cast<Mode>(mode);
  ImGui::Separator();
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("##endpoint", &u.live_endpoint);
  ImGui::SameLine();
  if (!model_.live()) {
    if (ImGui::Button("Connect")) model_.connect_live(u.live_endpoint);
  } else if (ImGui::Button("Disconnect")) {
    model_.disconnect_live();
  }
  if (workbench::LiveView* live = model_.live()) {
    const telemetry::LinkStatus status = live->state().status(live->now());
    const Rgba colour = status == telemetry::LinkStatus::Connected ? kOkText : kErrorText;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(im4(colour), "%s", live->status_line().c_str());
    ImGui::PopTextWrapPos();
    if (!live->state().last_error().empty()) ImGui::TextDisabled("last rejected: %s", live->state().last_error().c_str());
    // The robot says its colour in its match messages: one set up for the other colour shows at once.
    if (const auto& m = live->state().match(); m && !m->team.empty()) {
      const std::string ours = to_string(model_.team());
      if (m->team == ours) {
        ImGui::TextColored(im4(kOkText), "the robot plays %s", m->team.c_str());
      } else {
        ImGui::TextColored(im4(kWarningText), "the robot plays %s, the workbench %s (Match tab: team)", m->team.c_str(),
                           ours.c_str());
      }
    }
    ImGui::SetNextItemWidth(240);
    ImGui::InputText("##recordpath", &u.record_path);
    ImGui::SameLine();
    if (!live->recording()) {
      if (ImGui::Button("Record") && !live->start_recording(u.record_path, "workbench")) model_.report(true, live->error());
    } else if (ImGui::Button("Stop recording")) {
      live->stop_recording();
    }
    live_details(live->state(), live->ghosts());
    live_signals(*live, u.live_signals_all_history, u.live_signals_csv_path, model_);
  }
  teleop_section();
  ImGui::Separator();
  ImGui::TextUnformatted("Replay a recording or a match record (eurosim sim --record)");
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("##replaypath", &u.replay_path);
  ImGui::SameLine();
  if (ImGui::Button("Open")) model_.open_replay(u.replay_path);
  if (workbench::ReplaySession* r = model_.replay()) {
    ImGui::TextDisabled("%s: %zu frames, %s s", model_.replay_path().c_str(), r->frames().size(),
                        num(r->end_s() - r->start_s(), 1).c_str());
    if (ImGui::Button(r->playing() ? "Pause##replay" : "Play##replay")) r->toggle_play();
    ImGui::SameLine();
    float speed = static_cast<float>(r->speed());
    ImGui::SetNextItemWidth(140);
    if (ImGui::SliderFloat("speed##replay", &speed, 0.1f, 100.0f, "%.1fx", ImGuiSliderFlags_Logarithmic)) r->set_speed(speed);
    float t = static_cast<float>(r->cursor_s() - r->start_s());
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::SliderFloat("##replaytime", &t, 0.0f, static_cast<float>(r->end_s() - r->start_s()), "%.2f s")) {
      r->seek(r->start_s() + t);
    }
    replay_markers(*r);
    ImGui::TextDisabled("%zu of %zu frames applied", r->frames_applied(), r->frames().size());
    live_details(r->state(), r->ghosts());
    replay_timeline(*r);
  }
}

void WorkbenchWindow::live_details(const telemetry::LiveState& state, const std::vector<workbench::Ghost>& ghosts) {
  const telemetry::LinkCounters& c = state.counters();
  if (c.invalid > 0 || c.bad_framing > 0) {
    std::string by;
    for (int p = 1; p < telemetry::kProblemCount; ++p) {
      if (c.invalid_by_problem[static_cast<std::size_t>(p)] == 0) continue;
      by += std::string(by.empty() ? "" : ", ") + telemetry::to_string(static_cast<telemetry::Problem>(p)) + " " +
            std::to_string(c.invalid_by_problem[static_cast<std::size_t>(p)]);
    }
    if (c.bad_framing > 0) by += std::string(by.empty() ? "" : ", ") + "bad framing " + std::to_string(c.bad_framing);
    ImGui::TextColored(im4(kErrorText), "rejected: %s", by.c_str());
  }
  if (const auto& m = state.match()) ImGui::Text("match t = %s s, score %d : %d", num(m->time_s).c_str(), m->score, m->opponent_score);
  if (ImGui::BeginTable("robots", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const char* h : {"robot", "pose (mm, deg)", "state", "ghost drift"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const telemetry::RobotView& r : state.robots()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.name.c_str());
      ImGui::TableNextColumn();
      if (r.pose) {
        const double deg = std::remainder(r.pose->pose.theta_rad, 2.0 * 3.14159265358979323846) * 180.0 / 3.14159265358979323846;
        ImGui::Text("%s, %s, %s", num(r.pose->pose.position_mm.x, 0).c_str(), num(r.pose->pose.position_mm.y, 0).c_str(),
                    num(deg, 0).c_str());
      }
      ImGui::TableNextColumn();
      if (r.controller) ImGui::Text("%s %s", r.controller->state.c_str(), r.controller->target.c_str());
      ImGui::TableNextColumn();
      for (const workbench::Ghost& g : ghosts) {
        if (g.robot != r.name) continue;
        ImGui::TextColored(im4(g.warning ? kWarningText : kOkText), "%s mm, %s deg", num(g.drift_mm, 0).c_str(),
                           num(g.drift_deg, 0).c_str());
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip("where the robot is against where its latest plan says it should be; warned past %.0f mm or %.0f deg",
                            workbench::kGhostDriftWarnMm, workbench::kGhostDriftWarnDeg);
        }
      }
    }
    ImGui::EndTable();
  }
  // The score per rule, as the link's score topic last said it.
  const auto& scores = state.scores();
  if ((scores[0] || scores[1]) && ImGui::BeginTable("rules", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const char* h : {"score", "yellow", "green"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const auto row = [&](const char* name, int telemetry::ScoreMsg::*field) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      for (const auto& sc : scores) {
        ImGui::TableNextColumn();
        if (sc) ImGui::Text("%d", (*sc).*field);
      }
    };
    row("stands", &telemetry::ScoreMsg::stands);
    row("spotlights", &telemetry::ScoreMsg::spotlights);
    row("clapperboards", &telemetry::ScoreMsg::clapperboards);
    row("popcorn", &telemetry::ScoreMsg::popcorn);
    row("carpets", &telemetry::ScoreMsg::carpets);
    row("climbing", &telemetry::ScoreMsg::climbing);
    row("not forfeit", &telemetry::ScoreMsg::bonus);
    row("penalties", &telemetry::ScoreMsg::penalties);
    row("total", &telemetry::ScoreMsg::total);
    ImGui::EndTable();
  }
}

void WorkbenchWindow::replay_timeline(workbench::ReplaySession& r) {
  // The score over time (our team and the opponent), then the event list: a click seeks to the event.
  if (!r.scores().empty()) {
    chart::Series ours{"score", {}, {}, {}, {}, chart::palette(0), 2.0};
    chart::Series theirs{"opponent", {}, {}, {}, {}, chart::palette(1), 1.5};
    for (const workbench::ReplayScore& sc : r.scores()) {
      ours.x.push_back(sc.t_s - r.start_s());
      ours.y.push_back(sc.score);
      theirs.x.push_back(sc.t_s - r.start_s());
      theirs.y.push_back(sc.opponent_score);
    }
    line_chart("replay score", {ours, theirs}, 130.0f, {"time", "s"}, {"score", "points"},
               std::make_pair(0.0, r.end_s() - r.start_s()), r.cursor_s() - r.start_s(), &r.chart_view());
  }
  // Signals over time: stacked, one time axis, the cursor across them.
  SignalPlots p;
  p.id = "replay";
  p.series = &r.signals();
  p.available = [&] { return r.available_signals(); };
  p.set = [&](const std::string& names, std::string& error) { return r.set_signals(names, error); };
  p.csv = [&] { return r.signals_csv(); };
  p.t0_s = r.start_s();
  p.x_span = {0.0, r.end_s() - r.start_s()};
  p.cursor_x = r.cursor_s() - r.start_s();
  p.csv_path = &ui_->signals_csv_path;
  p.view = &r.chart_view();
  p.cache = &ui_->replay_signal_charts;
  p.revision = r.signals_revision();
  signal_plots(p, model_);
  if (r.events().empty()) return;
  ImGui::TextUnformatted("events (click to jump)");
  const std::optional<std::size_t> current = r.event_at_cursor();
  if (ImGui::BeginChild("replay events", ImVec2(0, 150), true)) {
    for (std::size_t i = 0; i < r.events().size(); ++i) {
      const workbench::ReplayEvent& e = r.events()[i];
      const std::string line = num(e.t_s - r.start_s(), 2, 7) + "  " + e.robot + "  " + e.kind + "  " + e.detail;
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable(line.c_str(), current && *current == i)) r.seek_event(i);
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
}

}  // namespace eurosim::render
