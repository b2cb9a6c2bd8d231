#include "grasp_bench/videos.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "grasp_bench/case_runner.h"
#include "render/hand_trial_video.h"

namespace wg::grasp_bench {

using nlohmann::json;

std::vector<json> SurprisingTrials(const std::map<int, CaseLines>& cases, int k) {
  std::vector<json> lost, held;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines)
      if (j["kind"] == "trial") (j["measured"]["held_run"].get<bool>() ? held : lost).push_back(j);
  const auto M = [](const json& j) { return j["predictors"]["M"].get<double>(); };
  std::stable_sort(lost.begin(), lost.end(),
                   [&](const json& a, const json& b) { return M(a) > M(b); });
  std::stable_sort(held.begin(), held.end(),
                   [&](const json& a, const json& b) { return M(a) < M(b); });
  std::vector<json> out;
  for (size_t i = 0; int(out.size()) < k && (i < lost.size() || i < held.size()); ++i) {
    if (i < lost.size()) out.push_back(lost[i]);
    if (int(out.size()) < k && i < held.size()) out.push_back(held[i]);
  }
  return out;
}

std::vector<std::string> RecordTrialVideos(
    const std::vector<json>& trials, const std::vector<Case>& cases,
    const std::function<const grasp::GraspRecord&(const Case&, int64_t)>& grasp_of,
    const std::string& out) {
  std::vector<std::string> files;
  std::filesystem::create_directories(std::filesystem::path(out) / "videos");
  for (const json& t : trials) {
    const Case& c = cases.at(t["case_index"].get<size_t>());
    const int64_t id = t["grasp_id"].get<int64_t>();
    const grasp::GraspRecord& g = grasp_of(c, id);
    char caption[200];
    std::snprintf(caption, sizeof(caption), "%s grasp %lld (%s): M %.3g, k* %.2f, %s",
                  c.name.c_str(), static_cast<long long>(id), t["face"].get<std::string>().c_str(),
                  t["predictors"]["M"].get<double>(), t["measured"]["k_star"].get<double>(),
                  t["measured"]["held_run"].get<bool>() ? "held" : "lost");
    const std::string path =
        (std::filesystem::path(out) / "videos" / (c.name + "_grasp_" + std::to_string(id) + ".mp4"))
            .string();
    render::HandTrialVideo video(path, caption);
    sim::RunBenchTrial(BenchSpecOf(c, g), g, TrialParams(),
                       [&video](sim::HandSimulation& hs) { video(hs); });
    video.Close();
    files.push_back(path);
  }
  return files;
}

}  // namespace wg::grasp_bench
