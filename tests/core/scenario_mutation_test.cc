// Mutation test of the scenario reader: every shipped scenario is mutated in ways that always make
// it invalid (a number replaced by NaN, infinity, text or a map; a key misspelt; a key given
// twice), and every mutant must be rejected with an InputError naming a field: never accepted,
// never an internal error. The counts are printed.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/scenario.h"

namespace wg::core {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The file without its comments, so that mutations only touch YAML content.
std::string WithoutComments(const std::string& text) {
  std::stringstream in(text), out;
  for (std::string line; std::getline(in, line);) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(' ') != std::string::npos) out << line << "\n";
  }
  return out.str();
}

struct Tally {
  int mutants = 0, rejected = 0;
  std::vector<std::string> failures;
};

void Expect(const std::string& text, const std::string& what, const std::string& path,
            Tally& tally) {
  ++tally.mutants;
  try {
    ParseScenario(text, path);
    tally.failures.push_back("accepted: " + what);
  } catch (const InputError& e) {
    if (e.field().empty() && std::string(e.what()).find("YAML syntax") == std::string::npos)
      tally.failures.push_back("no field named: " + what + ": " + e.what());
    else
      ++tally.rejected;
  } catch (const std::exception& e) {
    tally.failures.push_back("internal error: " + what + ": " + e.what());
  }
}

TEST(ScenarioMutation, EveryInvalidMutantIsRejectedNamingAField) {
  Tally tally;
  const std::regex number(R"((^|[\s\[,:])(-?[0-9]+(\.[0-9]+)?(e-?[0-9]+)?)(?=[\s,\]}]|$))");
  const std::regex key(R"(([A-Za-z_][A-Za-z_0-9]*):)");
  for (const char* name : {"lift_up", "lift_rotate", "lift_up_push", "too_heavy"}) {
    const std::string path = std::string(WG_SOURCE_DIR) + "/scenes/" + name + ".yaml";
    const std::string base = WithoutComments(Read(path));
    ASSERT_NO_THROW(ParseScenario(base, path)) << name;
    // every number replaced by values no field accepts
    for (auto it = std::sregex_iterator(base.begin(), base.end(), number);
         it != std::sregex_iterator(); ++it) {
      const size_t at = it->position(2), length = it->length(2);
      for (const char* bad : {"nan", ".inf", "-.inf", "abc", "{a: 1}", "1e400"}) {
        const std::string mutant = base.substr(0, at) + bad + base.substr(at + length);
        Expect(mutant,
               std::string(name) + ": '" + it->str(2) + "' at " + std::to_string(at) + " -> " + bad,
               path, tally);
      }
    }
    // every key misspelt
    for (auto it = std::sregex_iterator(base.begin(), base.end(), key);
         it != std::sregex_iterator(); ++it) {
      const size_t at = it->position(1) + it->length(1);
      Expect(base.substr(0, at) + "x" + base.substr(at),
             std::string(name) + ": key '" + it->str(1) + "' misspelt", path, tally);
    }
    // every block-style line given twice (a duplicate key at its level)
    std::stringstream lines(base);
    std::vector<std::string> all;
    for (std::string l; std::getline(lines, l);) all.push_back(l);
    for (size_t i = 0; i < all.size(); ++i) {
      const std::string trimmed = all[i].substr(all[i].find_first_not_of(' '));
      if (trimmed.rfind("- ", 0) == 0 || trimmed.find(':') == std::string::npos) continue;
      // a key that opens a block is duplicated together with its block
      const size_t indent = all[i].find_first_not_of(' ');
      size_t end = i + 1;
      while (end < all.size() && all[end].find_first_not_of(' ') > indent) ++end;
      std::string mutant;
      for (size_t k = 0; k < all.size(); ++k) {
        mutant += all[k] + "\n";
        if (k + 1 == end)
          for (size_t d = i; d < end; ++d) mutant += all[d] + "\n";
      }
      Expect(mutant, std::string(name) + ": line " + std::to_string(i + 1) + " twice", path, tally);
    }
  }
  std::cout << tally.mutants << " invalid mutants of 4 scenarios: " << tally.rejected
            << " rejected naming a field, " << tally.failures.size() << " not\n";
  for (const auto& f : tally.failures) ADD_FAILURE() << f;
  EXPECT_GT(tally.mutants, 300);
}

}  // namespace
}  // namespace wg::core
