// Which files of a campaign changed on disk since its database was written (fdibench replay
// --from-disk names them): against the texts stored apart, and, for a database written before
// they were, against the joined campaign text.
#include <gtest/gtest.h>

#include "fdi/runner/replay.hpp"

namespace fdi {
namespace replay_changed_files_test {

LoadedCampaign on_disk(std::vector<std::pair<std::string, std::string>> files) {
  LoadedCampaign c;
  c.files = std::move(files);
  return c;
}

TEST(ChangedFiles, AgainstTheStoredTexts) {
  CampaignMeta m;
  m.files = {{"c.yaml", "seed: 1\n"}, {"f.yaml", "a: 1\n"}, {"old.yaml", "x\n"}};
  EXPECT_TRUE(changed_files(m, on_disk(m.files)).empty());
  EXPECT_EQ(changed_files(m, on_disk({{"c.yaml", "seed: 1\n"}, {"f.yaml", "a: 2\n"}, {"new.yaml", "y\n"}})),
            (std::vector<std::string>{"f.yaml", "old.yaml (no longer read by the campaign)", "new.yaml (new)"}));
}

TEST(ChangedFiles, AgainstTheJoinedTextOfAnOlderDatabase) {
  CampaignMeta m;
  m.campaign_text = "--- c.yaml\nseed: 1\n\n--- f.yaml\na: 1\n";
  EXPECT_TRUE(changed_files(m, on_disk({{"c.yaml", "seed: 1\n"}, {"f.yaml", "a: 1\n"}})).empty());
  // A file whose text is the start of the stored one is changed all the same (its section must end
  // where the next begins).
  EXPECT_EQ(changed_files(m, on_disk({{"c.yaml", "seed: 1"}, {"f.yaml", "a: 1\n"}})), std::vector<std::string>{"c.yaml"});
  EXPECT_EQ(changed_files(m, on_disk({{"c.yaml", "seed: 1\n"}, {"f.yaml", "a: 12\n"}})), std::vector<std::string>{"f.yaml"});
}

}  // namespace replay_changed_files_test
}  // namespace fdi
