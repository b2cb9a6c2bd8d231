#include "grasp_bench/summary.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"
#include "grasp_bench/strategies.h"

namespace wg::grasp_bench {
namespace {

using nlohmann::json;

constexpr int kResamples = 1000;
constexpr uint64_t kBootstrapSeed = 1;

json Interval(const core::ProportionInterval& i) { return json::array({i.lo, i.hi}); }

struct Rates {
  int n = 0, run = 0, dex = 0, shaken = 0, shake_held = 0;
  std::vector<double> k;
  void Add(const json& trial) {
    ++n;
    const json& m = trial["measured"];
    run += m["held_run"].get<bool>();
    dex += m["held_dex"].get<bool>();
    k.push_back(m["k_star"].get<double>());
    if (!trial["shake"].is_null()) {
      ++shaken;
      shake_held += trial["shake"]["held_dex"].get<bool>();
    }
  }
  json ToJson() const {
    json j = {{"cases", n},
              {"held_run", run},
              {"held_dex", dex},
              {"rate_run", n ? double(run) / n : 0.0},
              {"wilson95_run", Interval(core::WilsonInterval(run, n))},
              {"rate_dex", n ? double(dex) / n : 0.0},
              {"wilson95_dex", Interval(core::WilsonInterval(dex, n))},
              {"median_k_star", core::Median(k)}};
    if (shaken > 0)
      j["shake"] = {{"tested", shaken},
                    {"held", shake_held},
                    {"wilson95", Interval(core::WilsonInterval(shake_held, shaken))}};
    return j;
  }
};

// trial lines of a case by grasp id
std::map<int64_t, const json*> TrialsById(const CaseLines& lines) {
  std::map<int64_t, const json*> m;
  for (const json& j : lines)
    if (j["kind"] == "trial") m[j["grasp_id"].get<int64_t>()] = &j;
  return m;
}

json Strategies(const std::map<int, CaseLines>& cases, json& cost) {
  std::map<std::string, std::map<std::string, Rates>> rates;  // strategy -> family -> rates
  double verify_wall = 0, verify_sim = 0;
  int verify_trials = 0, n_cases = 0;
  for (const auto& [index, lines] : cases) {
    const json& c = lines.back();
    const auto trials = TrialsById(lines);
    ++n_cases;
    for (const auto& [strategy, id] : c["choices"].items()) {
      const json& trial = *trials.at(id.get<int64_t>());
      rates[strategy][c["family"].get<std::string>()].Add(trial);
      rates[strategy]["all"].Add(trial);
    }
    const json& v = c["task_verified_cost"];
    if (!v.empty()) {
      verify_trials += v["trials"].get<int>();
      verify_sim += v["simulated_seconds"].get<double>();
      verify_wall += v["wall_seconds"].get<double>();
    }
  }
  cost = {{"cases", n_cases},
          {"trials_per_case", n_cases ? double(verify_trials) / n_cases : 0.0},
          {"simulated_seconds_per_case", n_cases ? verify_sim / n_cases : 0.0},
          {"wall_seconds_per_case", n_cases ? verify_wall / n_cases : 0.0}};
  json out = json::object();
  for (const std::string& s : StrategyNames()) {
    if (!rates.count(s)) continue;
    for (const auto& [family, r] : rates[s]) out[s][family] = r.ToJson();
  }
  return out;
}

struct Samples {
  std::map<std::string, std::vector<double>> predictor;
  std::vector<double> k_star;
  std::vector<bool> held;
};

Samples Collect(const std::map<int, CaseLines>& cases) {
  Samples s;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines) {
      if (j["kind"] != "trial") continue;
      for (const std::string& p : PredictorNames())
        s.predictor[p].push_back(j.at("predictors").at(p).get<double>());
      s.k_star.push_back(j["measured"]["k_star"].get<double>());
      s.held.push_back(j["measured"]["held_run"].get<bool>());
    }
  return s;
}

template <typename T>
std::vector<T> Pick(const std::vector<T>& v, const std::vector<int>& idx) {
  std::vector<T> out;
  out.reserve(idx.size());
  for (const int i : idx) out.push_back(v[i]);
  return out;
}

json Predictors(const Samples& s) {
  const int n = int(s.k_star.size());
  json out = json::object();
  for (const std::string& p : PredictorNames()) {
    const std::vector<double>& x = s.predictor.at(p);
    auto spearman = [&](const std::vector<int>& i) {
      return core::SpearmanCorrelation(Pick(x, i), Pick(s.k_star, i));
    };
    auto kendall = [&](const std::vector<int>& i) {
      return core::KendallTau(Pick(x, i), Pick(s.k_star, i));
    };
    auto auc = [&](const std::vector<int>& i) {
      return core::ComputeRoc(Pick(x, i), Pick(s.held, i)).auc;
    };
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    out[p] = {
        {"spearman_k_star", spearman(all)},
        {"spearman95", Interval(core::BootstrapInterval(n, spearman, kResamples, kBootstrapSeed))},
        {"kendall_k_star", kendall(all)},
        {"kendall95", Interval(core::BootstrapInterval(n, kendall, kResamples, kBootstrapSeed))},
        {"auc_held", auc(all)},
        {"auc95", Interval(core::BootstrapInterval(n, auc, kResamples, kBootstrapSeed))}};
  }
  return out;
}

json Protocol(const std::map<int, CaseLines>& cases) {
  int trials = 0, unstable = 0, missing = 0, not_stalled = 0, not_made = 0, held = 0;
  double wall = 0;
  std::vector<double> simulated;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines) {
      if (j["kind"] != "trial") continue;
      const json& m = j["measured"];
      ++trials;
      unstable += m["closed"]["unstable"].get<bool>();
      not_stalled += !m["closed"]["stalled"].get<bool>();
      // the grasp was never made: the fingers did not stall or closed on nothing
      not_made +=
          !m["closed"]["stalled"].get<bool>() || !(m["closed"]["normal_force"].get<double>() > 0);
      missing += !m["closed"]["finger_missing"].get<std::string>().empty();
      held += m["held_run"].get<bool>();
      wall += m["wall_seconds"].get<double>();
      simulated.push_back(m["simulated_seconds"].get<double>());
    }
  return {{"trials", trials},
          {"held_run", held},
          {"unstable_after_release", unstable},
          {"fingers_not_stalled", not_stalled},
          {"finger_without_contact", missing},
          {"grasp_not_made", not_made},
          {"median_simulated_seconds", core::Median(simulated)},
          {"wall_seconds_per_trial", trials ? wall / trials : 0.0},
          {"wall_seconds_trials_per_core_second", wall > 0 ? trials / wall : 0.0}};
}

void Strip(json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();)
      if (it.key().rfind("wall_seconds", 0) == 0)
        it = j.erase(it);
      else
        Strip(*it++);
  } else if (j.is_array()) {
    for (json& x : j) Strip(x);
  }
}

}  // namespace

const std::vector<std::string>& PredictorNames() {
  static const std::vector<std::string> names = {"M",    "epsilon",   "volume",
                                                 "k_l1", "k_preload", "k_fingers"};
  return names;
}

json SummariseResults(const std::map<int, CaseLines>& cases, const json& suite) {
  json cost;
  json summary = {{"suite", suite}, {"cases", cases.size()}, {"protocol", Protocol(cases)}};
  summary["strategies"] = Strategies(cases, cost);
  summary["task_verified_cost"] = cost;
  summary["predictors"] = Predictors(Collect(cases));
  return summary;
}

CaseLines StripTimings(const CaseLines& lines) {
  CaseLines out = lines;
  for (json& j : out) Strip(j);
  return out;
}

}  // namespace wg::grasp_bench
