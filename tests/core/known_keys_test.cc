#include "core/known_keys.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace wg::core {
namespace {

TEST(KnownKeys, ClosestNameFindsTyposAndRefusesFarNames) {
  const std::vector<std::string> keys = {"name", "size", "mass", "friction", "pose", "markers"};
  EXPECT_EQ(ClosestName("frictoin", keys), "friction");  // a swap of neighbours
  EXPECT_EQ(ClosestName("fricton", keys), "friction");   // a deletion
  EXPECT_EQ(ClosestName("masss", keys), "mass");         // an insertion
  EXPECT_EQ(ClosestName("marker", keys), "markers");
  EXPECT_EQ(ClosestName("colour", keys), "");  // nothing close: no suggestion
  EXPECT_EQ(ClosestName("x", {}), "");
}

TEST(KnownKeys, RejectNamesTheFieldTheKeyAndTheSuggestion) {
  try {
    CheckKeys({"name", "frictoin"}, {"name", "friction"}, "a.yaml", "objects[0]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "objects[0].frictoin");
    EXPECT_EQ(std::string(e.what()),
              "a.yaml: objects[0].frictoin: unknown key 'frictoin' (did you mean 'friction'?); "
              "known keys: name, friction");
  }
  EXPECT_NO_THROW(CheckKeys({"name"}, {"name", "friction"}, "a.yaml", ""));
  EXPECT_THROW(CheckKeys({"a"}, {}, "a.yaml", ""), InputError);
  try {
    CheckKeys({"name", "mass", "name"}, {"name", "mass"}, "a.yaml", "objects[1]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "a.yaml: objects[1].name: duplicate key 'name'");
  }
}

}  // namespace
}  // namespace wg::core
