// DrawSummary: summary.png of `bench agent`.
#include "benchmark/summary.h"
#include "plot/figure.h"

namespace wg::benchmark {
namespace {

using nlohmann::json;

plot::Bar RateBar(const std::string& label, const json& f) {
  plot::Bar b;
  b.label = label;
  b.value = f["success_rate"].get<double>();
  b.lo = f["wilson95"][0].get<double>();
  b.hi = f["wilson95"][1].get<double>();
  b.annotation =
      std::to_string(f["successes"].get<int>()) + "/" + std::to_string(f["runs"].get<int>());
  return b;
}

}  // namespace

void DrawSummary(const json& summary, const std::string& png_path) {
  plot::Figure fig(png_path, 1200, 600, "summary.png");
  fig.Title("bench agent: " + std::to_string(summary["scenarios"].get<int>()) + " runs");
  plot::BarChart rates;
  rates.title = "success rate per family (95 % Wilson interval)";
  rates.y_label = "success rate";
  rates.y_max = 1.15;
  for (const auto& [family, f] : summary["families"].items())
    rates.bars.push_back(RateBar(family, f));
  rates.bars.push_back(RateBar("all", summary["all"]));
  fig.Draw({0.07, 0.52, 0.12, 0.85}, rates);

  const json& c = summary["all"]["confusion"];
  plot::CountGrid confusion;
  confusion.title = "agent outcome vs physics (all runs)";
  confusion.rows = {"agent success", "agent failure"};
  confusion.columns = {"held", "not held"};
  confusion.column_label = "physics";
  confusion.values = {{c["success_held"].get<double>(), c["success_not_held"].get<double>()},
                      {c["failure_held"].get<double>(), c["failure_not_held"].get<double>()}};
  fig.Draw({0.70, 0.95, 0.60, 0.85}, confusion);

  plot::BarChart failures;
  failures.title = "failure classes by behaviour (all runs)";
  failures.y_label = "runs";
  for (const auto& [behaviour, n] : summary["all"]["failures"]["by_behaviour"].items())
    failures.bars.push_back(
        {behaviour, n.get<double>(), std::nullopt, std::nullopt, std::to_string(n.get<int>())});
  if (failures.bars.empty()) failures.title = "no run failed";  // not an empty frame to puzzle over
  fig.Draw({0.62, 0.97, 0.12, 0.45}, failures);
  fig.Commit();
}

}  // namespace wg::benchmark
