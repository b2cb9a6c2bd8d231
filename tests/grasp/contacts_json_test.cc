// The contacts.json / wrenches.json parser: accepted documents and errors naming the field.
#include "grasp/contacts_json.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"

namespace wg::grasp {
namespace {
using nlohmann::json;

json Good() {
  return json::parse(R"({"model": "pcwf", "mu": 0.8, "cone_edges": 6, "com": [0, 0, 0.1],
    "contacts": [{"p": [0.05, 0, 0.1], "n": [-1, 0, 0], "t": [0, 0, 1], "part": "f1"},
                 {"p": [-0.05, 0, 0.1], "n": [1, 0, 0], "mu": 0.3}]})");
}

// The InputError message for a document, or "" when it parses.
std::string ErrorOf(const json& doc) {
  try {
    ParseContacts(doc, "c.json");
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.source(), "c.json");
    return e.what();
  }
  return "";
}

TEST(ContactsJson, ParsesTheIssueFormat) {
  const ContactSet set = ParseContacts(Good(), "c.json");
  EXPECT_EQ(set.params.model, ContactModel::kPointWithFriction);
  EXPECT_EQ(set.params.mu, 0.8);
  EXPECT_EQ(set.params.cone_edges, 6);
  EXPECT_FALSE(set.torque_scale);
  ASSERT_EQ(set.contacts.size(), 2u);
  EXPECT_TRUE(set.contacts[0].t);
  EXPECT_FALSE(set.contacts[1].t);
  EXPECT_EQ(set.contacts[1].mu.value_or(-1), 0.3);
  EXPECT_EQ(set.com.z(), 0.1);
  json fpc = json::parse(R"({"model": "fpc", "com": [0, 0, 0], "contacts": []})");
  EXPECT_EQ(ParseContacts(fpc, "x").params.model, ContactModel::kFrictionless);
}

TEST(ContactsJson, RoundTripsThroughTheWriter) {
  ContactSet set = ParseContacts(Good(), "c.json");
  set.torque_scale = 12.5;
  const ContactSet again = ParseContacts(ContactsToJson(set), "again");
  EXPECT_EQ(ContactsToJson(again), ContactsToJson(set));
  EXPECT_EQ(again.torque_scale.value_or(0), 12.5);
  EXPECT_EQ(again.contacts[0].t->z(), 1.0);
}

TEST(ContactsJson, ErrorsNameTheField) {
  json doc = Good();
  doc.erase("model");
  EXPECT_NE(ErrorOf(doc).find("model: missing"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc["model"] = "hard";
  EXPECT_NE(ErrorOf(doc).find("model"), std::string::npos);
  doc = Good();
  doc["mu"] = "high";
  EXPECT_NE(ErrorOf(doc).find("mu: expected a number"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc.erase("mu");
  EXPECT_NE(ErrorOf(doc).find("mu: missing"), std::string::npos);
  doc = Good();
  doc["cone_edges"] = 2;
  EXPECT_NE(ErrorOf(doc).find("cone_edges"), std::string::npos);
  doc = Good();
  doc["cone_edges"] = 4294967299;  // would wrap to 3 if read as an int
  EXPECT_NE(ErrorOf(doc).find("cone_edges: must be within"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc["cone_egdes"] = 8;
  EXPECT_NE(ErrorOf(doc).find("cone_egdes: unknown key 'cone_egdes' (did you mean 'cone_edges'?)"),
            std::string::npos)
      << ErrorOf(doc);
  doc = Good();
  doc["contacts"][0]["normal"] = {0, 0, 1};
  EXPECT_NE(ErrorOf(doc).find("contacts[0].normal: unknown key"), std::string::npos)
      << ErrorOf(doc);
  doc = Good();
  doc["cone_edges"] = 8.5;
  EXPECT_NE(ErrorOf(doc).find("cone_edges: expected an integer"), std::string::npos);
  doc = Good();
  doc["com"] = {0, 0};
  EXPECT_NE(ErrorOf(doc).find("com: expected 3 numbers"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc["contacts"][1]["n"] = {0, 0, 0};
  EXPECT_NE(ErrorOf(doc).find("contacts[1].n: zero normal"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc["contacts"][0]["n"] = {0.577, 0.577, 0.577};
  EXPECT_NE(ErrorOf(doc).find("contacts[0].n: not a unit vector"), std::string::npos);
  doc = Good();
  doc["contacts"][0]["t"] = {-2, 0, 0};
  EXPECT_NE(ErrorOf(doc).find("contacts[0].t"), std::string::npos);
  doc = Good();
  doc["contacts"][1].erase("p");
  EXPECT_NE(ErrorOf(doc).find("contacts[1].p: missing"), std::string::npos);
  doc = Good();
  doc["contacts"][0]["p"][2] = "x";
  EXPECT_NE(ErrorOf(doc).find("contacts[0].p[2]"), std::string::npos) << ErrorOf(doc);
  doc = Good();
  doc["torque_scale"] = -1;
  EXPECT_NE(ErrorOf(doc).find("torque_scale"), std::string::npos);
  doc = Good();
  doc["contacts"] = json::object();
  EXPECT_NE(ErrorOf(doc).find("contacts: expected an array"), std::string::npos);
}

TEST(ContactsJson, WrenchesAndFiles) {
  const WrenchMatrix W = ParseWrenches(
      json::parse(R"({"wrenches": [[0, 0, -4.9, 0, 0, 0], [1, 2, 3, 4, 5, 6]]})"), "w");
  ASSERT_EQ(W.cols(), 2);
  EXPECT_EQ(W(5, 1), 6);
  EXPECT_THROW(ParseWrenches(json::parse(R"({"wrenches": [[0, 0, 1]]})"), "w"), core::InputError);
  EXPECT_THROW(ParseWrenches(json::parse(R"({"w": []})"), "w"), core::InputError);

  EXPECT_THROW(ReadContactsFile("/nonexistent/contacts.json"), core::InputError);
  const std::string path = ::testing::TempDir() + "/bad_contacts.json";
  std::ofstream(path) << "{\"model\": ";
  try {
    ReadContactsFile(path);
    ADD_FAILURE() << "no throw";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
    EXPECT_EQ(e.source(), path);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace wg::grasp
