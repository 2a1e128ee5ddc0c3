// render/aov.hpp is the one list of AOV names: names and codes round-trip,
// the feature plan and the reference read it, and docs/aov.md documents
// exactly the AOVs it lists (a row `| \`name\` |` per AOV, in order).
#include "reference/reference_renderer.hpp"
#include "render/aov.hpp"
#include "render/feature_plan.hpp"
#include "support/test_paths.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace clr {
namespace {

TEST(Aov, NamesAndCodesRoundTrip) {
  for (const AovName& entry : kAovNames) {
    EXPECT_EQ(parse_aov(entry.name), entry.aov) << entry.name;
    EXPECT_EQ(aov_name(entry.aov), entry.name);
  }
  EXPECT_FALSE(parse_aov("bogus"));
  EXPECT_FALSE(parse_aov(""));
  EXPECT_EQ(int(Aov::triangle_id), CLR_AOV_TRIANGLE_ID);
}

TEST(Aov, UnknownNameListsEveryKnownOne) {
  Scene scene;
  try {
    (void)make_feature_plan(scene, PlanOptions{"bogus"});
    FAIL() << "an unknown AOV was accepted";
  } catch (const std::runtime_error& e) {
    for (const AovName& entry : kAovNames)
      EXPECT_NE(std::string(e.what()).find(std::string(entry.name)), std::string::npos) << e.what();
  }
}

TEST(Aov, ReferenceReadsTheSameList) {
  for (const AovName& entry : kAovNames)
    EXPECT_EQ(ref::parse_aov(entry.name), entry.aov);
}

TEST(Aov, DocsListExactlyTheseAovsInOrder) {
  std::ifstream in(test::source_dir() / "docs" / "aov.md");
  ASSERT_TRUE(in) << "docs/aov.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::vector<std::string> documented;
  const std::regex row(R"(\n\| `([a-z-]+)` \|)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it)
    documented.push_back((*it)[1]);
  std::vector<std::string> listed;
  for (const AovName& entry : kAovNames)
    listed.emplace_back(entry.name);
  EXPECT_EQ(documented, listed);
}

} // namespace
} // namespace clr
