#include "benchmark/summary.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "core/statistics.h"

namespace wg::benchmark {
namespace {

using nlohmann::json;

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Length of the number starting at text[i] (digits, one decimal point, an exponent), 0 if none.
size_t NumberLength(const std::string& text, size_t i) {
  size_t j = i;
  if (j < text.size() && text[j] == '.') ++j;
  if (j >= text.size() || !IsDigit(text[j])) return 0;
  while (j < text.size() && (IsDigit(text[j]) || text[j] == '.')) ++j;
  if (j + 1 < text.size() && (text[j] == 'e' || text[j] == 'E')) {
    size_t k = j + 1;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    if (k < text.size() && IsDigit(text[k])) {
      j = k;
      while (j < text.size() && IsDigit(text[j])) ++j;
    }
  }
  return j - i;
}

// What one run counts as.
struct Run {
  std::string name, family, expected, outcome, behaviour, reason_class;
  std::optional<bool> held;
  std::optional<double> wall_seconds;
  int exit_code = 0;
  bool matched = false;
  bool regrasped = false;  // the agent set the object down turned and grasped it again
};

bool Matches(const BenchScenario& s, const Run& r) {
  if (s.scenario.expect) {
    const core::ExpectSpec& e = *s.scenario.expect;
    if (r.outcome != e.outcome) return false;
    if (e.held && r.held != e.held) return false;
    if (e.regrasp && r.regrasped != *e.regrasp) return false;
    return e.failed_behaviour.empty() || e.failed_behaviour == r.behaviour;
  }
  return r.outcome == s.expected;
}

Run ToRun(const RunRecord& rec) {
  const json& j = rec.report;
  Run r;
  r.name = rec.scenario.scenario.name;
  r.family = rec.scenario.family;
  r.expected = rec.scenario.expected;
  r.outcome = j.value("outcome", "error");
  if (r.outcome == "error") {
    r.exit_code = j.value("exit_code", -1);
    r.behaviour = "exit " + std::to_string(r.exit_code);
    if (j.value("signal", 0) > 0) r.behaviour = "signal " + std::to_string(j.value("signal", 0));
  } else {
    r.exit_code = r.outcome == "success" ? 0 : 1;
    r.behaviour = j.value("failed_behaviour", "");
  }
  if (r.outcome != "success")
    r.reason_class = r.behaviour + ": " + NormaliseReason(j.value("reason", ""));
  if (j.contains("physics") && j["physics"].contains("held"))
    r.held = j["physics"]["held"].get<bool>();
  if (j.contains("timings") && j["timings"].contains("total_wall_seconds"))
    r.wall_seconds = j["timings"]["total_wall_seconds"].get<double>();
  r.regrasped = j.contains("regrasp") && j["regrasp"].value("placed", false);
  r.matched = !r.expected.empty() && Matches(rec.scenario, r);
  return r;
}

json FamilySummary(const std::vector<const Run*>& runs) {
  int successes = 0, regrasps = 0, regrasp_successes = 0;
  std::map<std::string, int> exit_codes, by_behaviour, by_reason;
  std::map<std::string, int> confusion = {{"success_held", 0},
                                          {"success_not_held", 0},
                                          {"failure_held", 0},
                                          {"failure_not_held", 0},
                                          {"no_verdict", 0}};
  std::map<std::string, std::pair<int, int>> expected;  // outcome -> (runs, matched)
  std::vector<double> wall;
  json mismatched = json::array();
  for (const Run* r : runs) {
    const bool ok = r->outcome == "success";
    successes += ok;
    regrasps += r->regrasped;
    regrasp_successes += r->regrasped && ok;
    ++exit_codes[std::to_string(r->exit_code)];
    if (!ok) ++by_behaviour[r->behaviour], ++by_reason[r->reason_class];
    if (!r->held)
      ++confusion["no_verdict"];
    else
      ++confusion[std::string(ok ? "success" : "failure") + (*r->held ? "_held" : "_not_held")];
    if (r->wall_seconds) wall.push_back(*r->wall_seconds);
    if (!r->expected.empty()) {
      auto& [n, m] = expected[r->expected];
      ++n;
      m += r->matched;
      if (!r->matched) mismatched.push_back(r->name);
    }
  }
  const int n = int(runs.size());
  const core::ProportionInterval ci = core::WilsonInterval(successes, n);
  json exp = json::object();
  for (const auto& [outcome, counts] : expected)
    exp[outcome] = {{"runs", counts.first}, {"matched", counts.second}};
  return {{"runs", n},
          {"successes", successes},
          {"success_rate", n > 0 ? double(successes) / n : 0.0},
          {"wilson95", {ci.lo, ci.hi}},
          {"exit_codes", exit_codes},
          {"failures", {{"by_behaviour", by_behaviour}, {"by_reason", by_reason}}},
          {"confusion", confusion},
          {"regrasps", {{"runs", regrasps}, {"successes", regrasp_successes}}},
          {"expected", exp},
          {"mismatched", mismatched},
          {"wall_seconds",
           {{"median", core::Median(wall)},
            {"p90", core::Percentile(wall, 90)},
            {"max", wall.empty() ? 0.0 : *std::max_element(wall.begin(), wall.end())}}}};
}

json RunJson(const Run& r) {
  json j = {{"name", r.name},           {"family", r.family},     {"outcome", r.outcome},
            {"exit_code", r.exit_code}, {"expected", r.expected}, {"matched", r.matched}};
  if (!r.behaviour.empty()) j["failed_behaviour"] = r.behaviour;
  if (!r.reason_class.empty()) j["reason_class"] = r.reason_class;
  j["held"] = r.held ? json(*r.held) : json(nullptr);
  j["wall_seconds"] = r.wall_seconds ? json(*r.wall_seconds) : json(nullptr);
  j["regrasp"] = r.regrasped;
  return j;
}

// A parenthesised detail longer than this is a list (one cause per grasp tried) that would make
// every run its own class; the class keeps "(...)", the run's report keeps the list.
constexpr size_t kLongestDetail = 80;

// The index of the ')' that closes the '(' at `open`, or npos.
size_t ClosingParenthesis(const std::string& text, size_t open) {
  int depth = 0;
  for (size_t i = open; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

std::string CollapseLongDetails(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const size_t close = text[i] == '(' ? ClosingParenthesis(text, i) : std::string::npos;
    if (close != std::string::npos && close - i - 1 > kLongestDetail) {
      out += "(...)";
      i = close;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::string NormaliseReason(const std::string& reason) {
  std::string out;
  for (size_t i = 0; i < reason.size();) {
    // an exponent of a unit ("N/cm^2") is part of the unit
    const bool starts_token = i == 0 || (!IsNameChar(reason[i - 1]) && reason[i - 1] != '^');
    const size_t len = starts_token ? NumberLength(reason, i) : 0;
    // a number that runs into a name ("3rd", "53a1c") is part of that name
    if (len > 0 && !(i + len < reason.size() && IsNameChar(reason[i + len]))) {
      out += '#';
      i += len;
    } else {
      out += reason[i++];
    }
  }
  return CollapseLongDetails(out);
}

json Summarise(const std::vector<RunRecord>& records) {
  std::vector<Run> runs;
  for (const RunRecord& r : records) runs.push_back(ToRun(r));
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.name < b.name; });
  std::map<std::string, std::vector<const Run*>> by_family;
  std::vector<const Run*> all;
  for (const Run& r : runs) by_family[r.family].push_back(&r), all.push_back(&r);
  json families = json::object();
  for (const auto& [family, list] : by_family) families[family] = FamilySummary(list);
  json run_list = json::array();
  for (const Run& r : runs) run_list.push_back(RunJson(r));
  return {{"scenarios", int(runs.size())},
          {"families", families},
          {"all", FamilySummary(all)},
          {"runs", run_list}};
}

}  // namespace wg::benchmark
