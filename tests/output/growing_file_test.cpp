#include "output/growing_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "output/io_error.h"
#include "support/temp_dir.h"

namespace spp::output {
namespace {

namespace fs = std::filesystem;

TEST(GrowingFile, GrowsUnderItsPartialNameAndAppearsWholeAtCommit) {
  test::TempDir dir;
  const fs::path path = dir.path() / "t.csv", partial = dir.path() / "t.csv.partial";
  GrowingFile file(path.string());
  EXPECT_EQ(file.partialPath(), partial.string());
  std::fputs("a,b\n1,2\n", file.handle());
  file.flush();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(test::readFile(partial), "a,b\n1,2\n") << "flushed records are on disk";
  std::fputs("3,4\n", file.handle());
  file.commit();
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_EQ(test::readFile(path), "a,b\n1,2\n3,4\n");
}

TEST(GrowingFile, LeftUnfinishedItKeepsTheFlushedRecordsOnly) {
  test::TempDir dir;
  const fs::path path = dir.path() / "t.csv";
  {
    GrowingFile file(path.string());
    std::fputs("a,b\n", file.handle());
    file.flush();
    std::fputs("1,", file.handle());  // half a record, never flushed
  }
  EXPECT_FALSE(fs::exists(path)) << "nothing unfinished at the final name";
  EXPECT_EQ(test::readFile(dir.path() / "t.csv.partial"), "a,b\n");
}

TEST(GrowingFile, AFullDiskCutsThePartialFileBackToWholeRecords) {
  // A file size limit stands for the full disk: writes beyond it fail (EFBIG).
  test::TempDir dir;
  const fs::path path = dir.path() / "t.csv", partial = dir.path() / "t.csv.partial";
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  rlimit limited = saved;
  limited.rlim_cur = 10000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  bool failed = false;
  {
    GrowingFile file(path.string());
    const std::string record(29, 'x');
    for (int batch = 0; batch < 100 && !failed; ++batch) {
      // Batches of 7 records of 30 bytes: the limit falls inside one.
      for (int i = 0; i < 7; ++i) std::fprintf(file.handle(), "%s\n", record.c_str());
      try {
        file.flush();
      } catch (const IoError&) {
        failed = true;
      }
    }
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ASSERT_TRUE(failed);
  EXPECT_FALSE(fs::exists(path));
  const std::string kept = test::readFile(partial);
  EXPECT_EQ(kept.size() % 210, 0u) << "whole batches of whole records";
  EXPECT_GT(kept.size(), 0u);
}

TEST(GrowingFile, AWriteErrorOnADeviceIsAnIoError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // /dev/full is a device: written in place, and every write fails.
  GrowingFile file("/dev/full");
  EXPECT_EQ(file.partialPath(), "/dev/full");
  std::fputs("a,b\n", file.handle());
  EXPECT_THROW(file.flush(), IoError);
}

TEST(GrowingFile, AFolderThatIsNotThereIsAnIoError) {
  EXPECT_THROW(GrowingFile("/nonexistent-spp-folder/t.csv"), IoError);
}

}  // namespace
}  // namespace spp::output
