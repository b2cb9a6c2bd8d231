// The plots of the physics benchmark (summary.h): one page of success per strategy and family,
// one page of predicted against measured k* and of ROC curves.
#include <cmath>
#include <filesystem>

#include "core/statistics.h"
#include "grasp_bench/strategies.h"
#include "grasp_bench/summary.h"
#include "plot/figure.h"

namespace wg::grasp_bench {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// One panel per family (and "all"), one above the other, a bar per strategy.
void DrawStrategies(const json& summary, const std::string& path) {
  const json& strategies = summary["strategies"];
  std::vector<std::string> families;
  if (strategies.contains("task"))
    for (const auto& [family, r] : strategies["task"].items()) families.push_back(family);
  const int n = int(families.size());
  plot::Figure figure(path, 1300, 330 * n + 70, "bench grasps");
  figure.Title("Task success per strategy (held within 1 cm and 10 deg), 95 % Wilson intervals");
  const double top = 1 - 70.0 / (330 * n + 70), h = top / std::max(n, 1);
  for (int f = 0; f < n; ++f) {
    plot::BarChart chart;
    chart.title = families[f];
    chart.y_label = "success rate";
    chart.y_max = 1.15;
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
    figure.Draw({0.08, 0.98, top - h * (f + 1) + 0.22 * h, top - h * f - 0.12 * h}, chart);
  }
  figure.Commit();
}

void DrawPredictors(const std::map<int, CaseLines>& cases, const json& summary,
                    const std::string& path) {
  plot::Series l1{"M x squeeze (L1 GWS)", {}, {}, plot::Series::kPoints, 0};
  plot::Series preload{"preload-bounded, soft fingers", {}, {}, plot::Series::kPoints, 1};
  plot::Series fingers{"finger budgets, soft fingers", {}, {}, plot::Series::kPoints, 2};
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
      fingers.x.push_back(j.at("predictors").at("k_fingers").get<double>());
      fingers.y.push_back(k);
      for (const std::string& p : PredictorNames())
        score[p].push_back(j.at("predictors").at(p).get<double>());
      held.push_back(j["measured"]["held_run"].get<bool>());
    }
  plot::Figure figure(path, 1500, 700, "bench grasps");
  figure.Title("What the measures predict");
  plot::LineChart scatter;
  scatter.title = "predicted vs measured k* (0: not held)";
  scatter.x_label = "predicted multiplier of the task wrench";
  scatter.y_label = "measured k* (capped)";
  scatter.log_x = true;
  scatter.y_range = plot::Range{-0.1, 4.2};
  scatter.legend = plot::LineChart::kInsideTopLeft;
  // y = x, sampled (the axes differ: x logarithmic, y linear)
  plot::Series diagonal{"measured = predicted", {}, {}, plot::Series::kDashed, 6};
  for (int i = 0; i <= 40; ++i) {
    diagonal.x.push_back(0.1 * std::pow(42.0, i / 40.0));
    diagonal.y.push_back(diagonal.x.back());
  }
  scatter.series = {l1, preload, fingers, diagonal};
  figure.Draw({0.06, 0.47, 0.1, 0.86}, scatter);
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
  roc.legend = plot::LineChart::kInsideBottomRight;
  figure.Draw({0.56, 0.97, 0.1, 0.86}, roc);
  figure.Commit();
}

}  // namespace

void DrawResults(const std::map<int, CaseLines>& cases, const json& summary,
                 const std::string& out) {
  DrawStrategies(summary, (fs::path(out) / "strategies.png").string());
  DrawPredictors(cases, summary, (fs::path(out) / "predictors.png").string());
}

}  // namespace wg::grasp_bench
