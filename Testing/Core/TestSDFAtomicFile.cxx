// vtkSDFAtomicFile: a target is replaced whole or not at all, and no temporary file
// outlives a write, whatever fails (a missing directory, a directory as target, a full
// disk, a short write, a failed rename).
#include "SDFTestOutput.h"
#include "vtkSDFAtomicFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using sdftest::FileSizeLimit;
using sdftest::Listing;

void WriteOld(const fs::path& target)
{
  std::ofstream(target, std::ios::binary) << "old";
}

// A fresh test folder holding `name` with the text "old": the target a write replaces.
fs::path OldTarget(const std::string& folder, const std::string& name)
{
  const fs::path target = sdftest::FreshOutputDirectory(folder) / name;
  WriteOld(target);
  return target;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

TEST(SDFAtomicFile, CommitReplacesTheTargetWhole)
{
  const fs::path target = OldTarget("atomic-commit", "out.vdb");
  const fs::path dir = target.parent_path();
  vtkSDFAtomicFile file;
  ASSERT_TRUE(file.Open(target.string())) << file.GetError();
  // "<stem>.tmp<pid><ext>" beside the target, and the target untouched until Commit().
  EXPECT_EQ(fs::path(file.GetTemporaryName()).filename().string(),
    "out.tmp" + std::to_string(getpid()) + ".vdb");
  file.GetStream() << "new ";
  file.Write("bytes", 5);
  EXPECT_EQ(sdftest::ReadText(target), "old");
  EXPECT_EQ(Listing(dir).size(), 2u);
  ASSERT_TRUE(file.Commit()) << file.GetError();
  EXPECT_EQ(sdftest::ReadText(target), "new bytes");
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "out.vdb" });
  EXPECT_TRUE(file.GetTemporaryName().empty());
}

TEST(SDFAtomicFile, AbortAndDestructorRemoveTheTemporaryFile)
{
  const fs::path target = OldTarget("atomic-abort", "out.json");
  const fs::path dir = target.parent_path();
  {
    vtkSDFAtomicFile file;
    ASSERT_TRUE(file.Open(target.string()));
    file.GetStream() << "never";
    file.Abort();
    EXPECT_EQ(Listing(dir), std::vector<std::string>{ "out.json" });
    EXPECT_FALSE(file.Commit()); // nothing open any more
    ASSERT_TRUE(file.Open(target.string()));
    file.GetStream() << "never either";
  }
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "out.json" });
  EXPECT_EQ(sdftest::ReadText(target), "old");
}

TEST(SDFAtomicFile, UnwritableTargetsAreRefusedAtOpen)
{
  const fs::path dir = sdftest::FreshOutputDirectory("atomic-open");
  vtkSDFAtomicFile file;
  // The directory is named whole, however long its path.
  const std::string longName(100, 'm');
  EXPECT_FALSE(file.Open((dir / longName / "x.png").string()));
  EXPECT_TRUE(Contains(file.GetError(), (dir / longName).string() + "' does not exist"))
    << file.GetError();
  fs::create_directory(dir / "adir");
  EXPECT_FALSE(file.Open((dir / "adir").string()));
  EXPECT_EQ(file.GetError(), "it is a directory");
  WriteOld(dir / "plain");
  EXPECT_FALSE(file.Open((dir / "plain" / "x.png").string()));
  EXPECT_TRUE(Contains(file.GetError(), "is not a directory")) << file.GetError();
  EXPECT_FALSE(file.Open(""));
  EXPECT_EQ(file.GetError(), "no file name");
  EXPECT_EQ(vtkSDFAtomicFile::WhyNotWritable((dir / "fine.png").string()), "");
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{ "adir", "plain" }));
}

TEST(SDFAtomicFile, AFullDiskKeepsTheOldTarget)
{
  const fs::path target = OldTarget("atomic-full", "big.vtp");
  const fs::path dir = target.parent_path();
  const std::string big(1 << 16, 'x');
  std::string why;
  {
    FileSizeLimit limit(4096);
    EXPECT_FALSE(vtkSDFAtomicFile::WriteBytes(big.data(), big.size(), target.string(), why));
  }
  EXPECT_TRUE(Contains(why, "File too large")) << why;
  EXPECT_EQ(sdftest::ReadText(target), "old");
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "big.vtp" });
  // Without the limit the same write succeeds.
  EXPECT_TRUE(vtkSDFAtomicFile::WriteBytes(big.data(), big.size(), target.string(), why)) << why;
  EXPECT_EQ(sdftest::ReadText(target), big);
}

TEST(SDFAtomicFile, AShortFileOrAFailedRenameIsAnError)
{
  const fs::path target = OldTarget("atomic-short", "out.ply");
  const fs::path dir = target.parent_path();
  vtkSDFAtomicFile file;
  ASSERT_TRUE(file.Open(target.string()));
  file.Write("1234", 4);
  EXPECT_FALSE(file.Commit(10)); // a writer that wrote fewer bytes than its header says
  EXPECT_TRUE(Contains(file.GetError(), "holds 4 of 10 bytes")) << file.GetError();
  EXPECT_EQ(Listing(dir), std::vector<std::string>{ "out.ply" });

  // The target became a non-empty directory after Open(): the rename fails.
  const fs::path late = dir / "late.ply";
  ASSERT_TRUE(file.Open(late.string()));
  fs::create_directory(late);
  WriteOld(late / "inside");
  file.Write("x", 1);
  EXPECT_FALSE(file.Commit());
  EXPECT_FALSE(file.GetError().empty());
  EXPECT_EQ(Listing(dir), (std::vector<std::string>{ "late.ply", "out.ply" }));
  EXPECT_EQ(sdftest::ReadText(target), "old");
}
