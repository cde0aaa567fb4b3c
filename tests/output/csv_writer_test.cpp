#include "output/csv_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "output/atomic_file.h"
#include "output/io_error.h"
#include "support/temp_dir.h"

namespace spp::output {
namespace {

TEST(CsvWriter, WritesShortestRoundTripNumbers) {
  test::TempDir dir;
  const auto path = dir.path() / "x.csv";
  {
    AtomicFile file(path.string());
    CsvWriter w(file.handle());
    w.header();
    simulation::Sample s;
    s.t = 0.1;
    s.x = -1.0 / 3.0;
    s.polar.psi = 1e-300;
    w.row(s);
    w.finish("x.csv");
    EXPECT_FALSE(std::filesystem::exists(path)) << "not at its final name before commit";
    file.commit();
  }
  EXPECT_EQ(test::readFile(path),
            "t,x,y,v1,v2,S11,S12,v,phi,s,theta,psi\n"
            "0.1,-0.3333333333333333,0,0,0,0,0,0,0,0,0,1e-300\n");
}

TEST(AtomicFile, LeavesNothingWhenNotCommitted) {
  test::TempDir dir;
  {
    AtomicFile file((dir.path() / "y.csv").string());
    std::fputs("half", file.handle());
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(AtomicFile, WritesDevicesInPlace) {
  {
    AtomicFile file("/dev/null");
    std::fputs("discarded", file.handle());
    file.commit();
  }
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null")) << "/dev/null is still a device";
  AtomicFile full("/dev/full");
  std::fputs("more than fits", full.handle());
  EXPECT_THROW(full.commit(), IoError);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

TEST(AtomicFile, ReportsAMissingFolder) {
  EXPECT_THROW(AtomicFile("/nonexistent-dir/z.csv"), IoError);
}

TEST(CsvWriter, ReportsAFullDisk) {
  // /dev/full fails every write with ENOSPC.
  std::FILE* full = std::fopen("/dev/full", "wb");
  ASSERT_NE(full, nullptr);
  CsvWriter w(full);
  w.header();
  try {
    w.finish("/dev/full");
    FAIL() << "a full disk must be reported";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  std::fclose(full);
}

}  // namespace
}  // namespace spp::output
