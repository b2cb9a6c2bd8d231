// The plots of the physics benchmark (summary.h): one page of success per strategy and family,
// one page of predicted against measured k* and of ROC curves.
#include <filesystem>

#include "core/statistics.h"
#include "grasp_bench/strategies.h"
#include "grasp_bench/summary.h"
#include "plot/figure.h"

namespace wg::grasp_bench {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

void DrawStrategies(const json& summary, const std::string& path) {
  const json& strategies = summary["strategies"];
  std::vector<std::string> families;
  if (strategies.contains("task"))
    for (const auto& [family, r] : strategies["task"].items()) families.push_back(family);
  const int n = int(families.size());
  plot::Figure figure(path, 1400, 420 * ((n + 1) / 2) + 60, "bench grasps");
  figure.Title("Task success of each strategy's grasp (run criterion: 1 cm, 10 deg), 95 % Wilson");
  for (int f = 0; f < n; ++f) {
    plot::BarChart chart;
    chart.title = families[f];
    chart.y_label = "success rate";
    chart.y_max = 1.05;
    for (const std::string& s : StrategyNames()) {
      if (!strategies.contains(s) || !strategies[s].contains(families[f])) continue;
      const json& r = strategies[s][families[f]];
      plot::Bar bar;
      bar.label = s;
      bar.value = r["rate_run"].get<double>();
      bar.lo = r["wilson95_run"][0].get<double>();
      bar.hi = r["wilson95_run"][1].get<double>();
      bar.annotation =
          std::to_string(r["held_run"].get<int>()) + "/" + std::to_string(r["cases"].get<int>());
      chart.bars.push_back(bar);
    }
    const int rows = (n + 1) / 2;
    const double h = 0.92 / rows;
    const int row = f / 2, col = f % 2;
    figure.Draw(
        {0.06 + 0.5 * col, 0.46 + 0.5 * col, 0.92 - h * (row + 1) + 0.08, 0.92 - h * row - 0.04},
        chart);
  }
  figure.Commit();
}

void DrawPredictors(const std::map<int, CaseLines>& cases, const json& summary,
                    const std::string& path) {
  plot::Series l1{"M x squeeze (L1 GWS)", {}, {}, plot::Series::kPoints, 0};
  plot::Series preload{"preload-bounded, soft fingers", {}, {}, plot::Series::kPoints, 1};
  std::map<std::string, std::vector<double>> score;
  std::vector<bool> held;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines) {
      if (j["kind"] != "trial") continue;
      const double k = j["measured"]["k_star"].get<double>();
      l1.x.push_back(j["predictors"]["k_l1"].get<double>());
      l1.y.push_back(k);
      preload.x.push_back(j["predictors"]["k_preload"].get<double>());
      preload.y.push_back(k);
      for (const std::string& p : PredictorNames())
        score[p].push_back(j.at("predictors").at(p).get<double>());
      held.push_back(j["measured"]["held_run"].get<bool>());
    }
  plot::Figure figure(path, 1400, 620, "bench grasps");
  figure.Title("What the measures predict");
  plot::LineChart scatter;
  scatter.title = "predicted against measured k* (capped at the margin's maximum)";
  scatter.x_label = "predicted multiplier of the task wrench";
  scatter.y_label = "measured k*";
  scatter.log_x = scatter.log_y = true;
  scatter.diagonal = true;
  scatter.series = {l1, preload};
  figure.Draw({0.06, 0.40, 0.1, 0.86}, scatter);
  plot::LineChart roc;
  roc.title = "ROC for task success";
  roc.x_label = "false positive rate";
  roc.y_label = "true positive rate";
  roc.x_range = plot::Range{0, 1};
  roc.y_range = plot::Range{0, 1};
  roc.diagonal = true;
  int color = 0;
  for (const std::string& p : PredictorNames()) {
    const core::RocCurve c = core::ComputeRoc(score[p], held);
    char label[64];
    std::snprintf(label, sizeof(label), "%s (AUC %.2f)", p.c_str(),
                  summary["predictors"][p]["auc_held"].get<double>());
    roc.series.push_back({label, c.fpr, c.tpr, plot::Series::kLine, color++});
  }
  figure.Draw({0.58, 0.80, 0.1, 0.86}, roc);
  figure.Commit();
}

}  // namespace

void DrawResults(const std::map<int, CaseLines>& cases, const json& summary,
                 const std::string& out) {
  DrawStrategies(summary, (fs::path(out) / "strategies.png").string());
  DrawPredictors(cases, summary, (fs::path(out) / "predictors.png").string());
}

}  // namespace wg::grasp_bench
