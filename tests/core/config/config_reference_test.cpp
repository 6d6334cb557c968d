// docs/config.md is the reference generated from the schema: it must be up to date, and it must
// list every key the schema declares.
#include "core/config/config_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarm::core::config {
namespace {

TEST(ConfigReferenceTest, DocsMatchTheSchema) {
  const std::filesystem::path path = std::filesystem::path(BNL_SOURCE_DIR) / "docs/config.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == ConfigReferenceMarkdown())
      << path << " is out of date with the config schema; regenerate it with\n"
      << "  build/bin/swarm config-reference > docs/config.md";
}

TEST(ConfigReferenceTest, ListsKeysOfEveryKind) {
  const std::string md = ConfigReferenceMarkdown();
  for (const char* row : {
           "| `dt_s` | number | s | > 0 | `0.2` |",
           "| `formations[].robots[].radius_m` | number | m |",
           "| `formations[].topology` | one of: complete, ring, chain, leader_follower, custom |",
           "| `domain_id` | auto or integer |  | auto or 0..230 | `auto` |",
           "| `seed` | integer |",
           "| `hidden_sizes` | list of integers | units |",
           "| `formations` | list of mappings |  | not empty | required |",
           "## security",
       }) {
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
}

}  // namespace
}  // namespace swarm::core::config
