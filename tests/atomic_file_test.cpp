// Files committed together: a run's tables and its summary appear as a set
// or not at all.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tethersim/app/atomic_file.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, CommitTogetherLeavesNoHalfOfTheSet) {
  const fs::path dir = tethersim::testing::FreshTempDir("atomic", "set");
  fs::create_directories(dir);
  {
    tethersim::AtomicFile csv((dir / "timeseries.csv").string());
    tethersim::AtomicFile summary((dir / "summary.json").string());
    csv.Write("time_s\n0\n");
    summary.Write("{}\n");
    // The summary's rename fails (its folder does not exist): the CSV,
    // renamed first, must not stay behind looking complete.
    EXPECT_THROW(tethersim::CommitTogether({{&csv, (dir / "timeseries.csv").string()},
                                            {&summary, (dir / "missing" / "summary.json").string()}}),
                 std::runtime_error);
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "a file or a temporary file stayed behind";
  {
    tethersim::AtomicFile csv((dir / "timeseries.csv").string());
    tethersim::AtomicFile summary((dir / "summary.json").string());
    csv.Write("time_s\n0\n");
    summary.Write("{}\n");
    tethersim::CommitTogether({{&csv, (dir / "timeseries.csv").string()}, {&summary, (dir / "summary.json").string()}});
  }
  EXPECT_EQ(tethersim::testing::Slurp(dir / "timeseries.csv"), "time_s\n0\n");
  EXPECT_EQ(tethersim::testing::Slurp(dir / "summary.json"), "{}\n");
  fs::remove_all(dir);
}

// A folder someone sent may hold a symbolic link where the temporary file
// goes (".<name>.tmp-<pid>"): it is replaced, never written through.
TEST(AtomicFile, APlantedLinkAtTheTemporaryNameIsNotFollowed) {
  const fs::path dir = tethersim::testing::FreshTempDir("atomic", "link");
  fs::create_directories(dir / "outside");
  const fs::path target = dir / "outside" / "victim.txt";
  { std::ofstream(target) << "keep"; }
  const fs::path page = dir / "replay.html";
  fs::create_symlink(target, dir / (".replay.html.tmp-" + std::to_string(::getpid())));
  tethersim::WriteFileAtomic(page.string(), "page");
  EXPECT_EQ(tethersim::testing::Slurp(target), "keep");
  EXPECT_EQ(tethersim::testing::Slurp(page), "page");
  EXPECT_FALSE(fs::is_symlink(page));
  EXPECT_FALSE(fs::exists(dir / (".replay.html.tmp-" + std::to_string(::getpid()))));
  fs::remove_all(dir);
}

TEST(AtomicFile, AKilledWritersTemporaryNameIsKnown) {
  EXPECT_TRUE(tethersim::IsOthersTemporaryName(".timeseries.csv.tmp-1"));
  EXPECT_FALSE(tethersim::IsOthersTemporaryName(".timeseries.csv.tmp-" + std::to_string(::getpid())));
  EXPECT_FALSE(tethersim::IsOthersTemporaryName("timeseries.csv.tmp-1"));
  EXPECT_FALSE(tethersim::IsOthersTemporaryName(".timeseries.csv.tmp-"));
  EXPECT_FALSE(tethersim::IsOthersTemporaryName(".notes.tmp-12x"));
}

}  // namespace
