// The Training tab: the training form, the job's progress, curves and weights, and the policy comparison.
#include "render/WorkbenchWindow.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "render/Widgets.h"
#include "render/WorkbenchUi.h"
#include "render/Plots.h"

namespace eurosim::render {

void WorkbenchWindow::training_tab() {
  Ui& u = *ui_;
  const workbench::TrainingJob* job = model_.training();
  const bool running = job != nullptr && !job->done();
  ImGui::TextUnformatted("Train a policy (SARSA(lambda), linear or neural value function)");
  ImGui::BeginDisabled(running);
  ImGui::InputText("maps", &u.train_maps);
  ImGui::InputText("features", &u.train_features);
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("weights", &u.train_weights, "single\0per-action\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  static const char* const kParamNames[] = {"normal", "multi", "initial", "tuned", "stable", "stable-neural"};
  if (ImGui::Combo("params", &u.train_params, "normal\0multi\0initial\0tuned\0stable\0stable-neural\0") ||
      !u.params_loaded) {
    u.params = *learn::find_params_preset(kParamNames[u.train_params]);  // a preset fills in the values
    u.params_loaded = true;
  }
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("alpha", &u.params.alpha, 0.0, 0.0, "%.3f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("gamma", &u.params.gamma, 0.0, 0.0, "%.3f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("rho", &u.params.rho, 0.0, 0.0, "%.3f");
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("value function", &u.train_approximator, "linear\0neural\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::BeginDisabled(u.train_approximator == 0);
  ImGui::InputText("hidden", &u.train_hidden);
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("keep best every", &u.train_select_every, 50, 250);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Every N episodes the greedy policy is played on the training maps and the best snapshot is kept (0: off)");
  }
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("episodes", &u.train_episodes, 1000, 10000);
  ImGui::SetNextItemWidth(110);
  ImGui::InputInt("runs", &u.train_runs);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("seed##train", &u.train_seed);
  ImGui::EndDisabled();
  if (!running && ImGui::Button("Train")) {
    std::string error;
    workbench::TrainingSpec spec;
    std::istringstream words(u.train_maps);
    for (std::string w; words >> w;) spec.map_paths.push_back(w);
    const auto features = learn::parse_feature_set(u.train_features, error);
    static const char* const kParams[] = {"normal", "multi", "initial", "tuned", "stable", "stable-neural"};
    std::vector<int> hidden;
    if (!features) {
      model_.report(true, "features: " + error);
    } else if (u.train_approximator == 1 && !learn::parse_hidden_layers(u.train_hidden, hidden, error)) {
      model_.report(true, "hidden: " + error);
    } else if (spec.map_paths.empty()) {
      model_.report(true, "training needs at least one grid map file");
    } else {
      spec.config.features = *features;
      spec.config.weights = u.train_weights == 1 ? learn::WeightsMode::PerAction : learn::WeightsMode::Single;
      if (u.train_approximator == 1) {
        spec.config.approximator = learn::Approximator::Neural;
        spec.config.hidden = hidden;
      }
      spec.config.select_every = std::clamp(u.train_select_every, 0, 10'000'000);
      spec.config.params = u.params;  // the job checks the ranges and fails with a message when they are off
      const learn::SarsaParams preset = *learn::find_params_preset(kParams[u.train_params]);
      const bool edited = preset.alpha != u.params.alpha || preset.gamma != u.params.gamma || preset.rho != u.params.rho;
      spec.config.params_name = edited ? std::string("custom") : std::string(kParams[u.train_params]);
      spec.config.episodes = std::clamp(u.train_episodes, 1, 10'000'000);
      spec.config.seed = static_cast<std::uint64_t>(std::max(0, u.train_seed));
      spec.runs = std::clamp(u.train_runs, 1, 64);
      spec.threads = 2;
      model_.start_training(std::move(spec));
      job = model_.training();
    }
  }
  if (running && ImGui::Button("Cancel")) model_.command("cancel-training");
  if (job == nullptr) {
    ImGui::TextDisabled("no training yet");
  } else {
    const workbench::JobSnapshot snap = job->snapshot();
    const float done = snap.episodes_total > 0 ? static_cast<float>(snap.episodes_done) / static_cast<float>(snap.episodes_total) : 0.0f;
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%lld / %lld episodes", static_cast<long long>(snap.episodes_done),
                  static_cast<long long>(snap.episodes_total));
    ImGui::ProgressBar(done, ImVec2(-FLT_MIN, 0), overlay);
    ImGui::Text("%s, %d of %zu runs finished", workbench::to_string(snap.state), snap.runs_finished, snap.runs.size());
    if (!snap.message.empty()) {
      ImGui::TextColored(im4(snap.state == workbench::JobState::Failed ? kErrorText : kOkText), "%s", snap.message.c_str());
    }
    ImGui::TextUnformatted("learning curve: mean Pf per bucket, moving average bold");
    const double per_point = static_cast<double>(job->spec().config.episodes) / std::max(1, job->spec().config.curve_points);
    line_chart("curve", learning_curves(snap.runs, per_point), 170.0f, {"episodes", ""}, {"mean Pf", "points"});
    if (job->spec().config.approximator == learn::Approximator::Neural) {
      ImGui::TextDisabled("a neural value function has no weight table: plans explain it by gradient x input");
    } else {
      ImGui::TextUnformatted("weights: features x runs (thesis figure 5.1)");
    }
    std::vector<std::string> columns;
    for (int c : snap.weights.column_runs) columns.push_back("run " + std::to_string(c));
    std::vector<double> values;
    for (Eigen::Index r = 0; r < snap.weights.values.rows(); ++r) {
      for (Eigen::Index c = 0; c < snap.weights.values.cols(); ++c) values.push_back(snap.weights.values(r, c));
    }
    heat_map("weights", snap.weights.row_names, columns, values, 12.0f, "weight");
    if (!snap.policies.empty()) {
      ImGui::SetNextItemWidth(220);
      ImGui::InputText("##savepolicy", &u.save_policy_path);
      ImGui::SameLine();
      if (ImGui::Button("Save best run")) model_.save_best_policy(u.save_policy_path);
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Compare policies on maps (greedy play beside the optimum)");
  ImGui::InputText("policies", &u.eval_policies);
  ImGui::InputText("maps##eval", &u.eval_maps);
  if (ImGui::Button("Evaluate")) {
    std::vector<std::string> policies;
    std::vector<std::string> maps;
    std::istringstream p(u.eval_policies);
    for (std::string w; p >> w;) policies.push_back(w);
    std::istringstream m(u.eval_maps);
    for (std::string w; m >> w;) maps.push_back(w);
    model_.evaluate(policies, maps);
  }
  if (const auto& evaluation = model_.evaluation()) {
    const auto& names = model_.evaluation_names();
    std::vector<chart::BoxItem> boxes;
    for (std::size_t i = 0; i < evaluation->policies.size(); ++i) boxes.push_back({names[i], evaluation->policies[i].gap});
    ImGui::TextUnformatted("gap to the optimum per policy, across maps (figure 5.2)");
    box_plot("gaps", boxes, 170.0f, {"gap to the optimum", "points"}, 0.0, "optimum");
    if (ImGui::BeginTable("eval", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      for (const char* h : {"policy", "map", "score", "gap"}) ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (std::size_t i = 0; i < evaluation->policies.size(); ++i) {
        for (std::size_t m = 0; m < evaluation->map_names.size(); ++m) {
          const learn::PolicyOnMap& r = evaluation->policies[i].maps[m];
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(names[i].c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(evaluation->map_names[m].c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(num(r.score, 1).c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(num(r.gap, 1).c_str());
        }
      }
      ImGui::EndTable();
    }
  }
}

}  // namespace eurosim::render
