// The one atomic write (io/atomic_file.hpp): whole files or none, no temporary left behind.

#include "autotelic/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "test_support.hpp"

using namespace autotelic::io;
namespace fs = std::filesystem;
using autotelic::testing_support::slurp;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("atomic-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  const fs::path d = scratch("write");
  ASSERT_EQ(write_atomic((d / "a.txt").string(), "hello\n"), "");
  EXPECT_EQ(slurp(d / "a.txt"), "hello\n");
  EXPECT_FALSE(fs::exists(d / "a.txt.tmp"));
  ASSERT_EQ(write_atomic((d / "a.txt").string(), "again", false), "");  // replaces, without the fsyncs
  EXPECT_EQ(slurp(d / "a.txt"), "again");
  fs::remove_all(d);
}

TEST(AtomicFile, LargePiecesAndManySmallOnesArriveInOrder) {
  const fs::path d = scratch("large");
  std::string expected;
  {
    AtomicFile f((d / "big.bin").string());
    for (int i = 0; i < 5000; ++i) {
      const std::string piece = std::to_string(i) + ",";
      f.append(piece);
      expected += piece;
    }
    const std::string big(300000, 'x');  // larger than the buffer: written straight through
    f.append(big);
    expected += big;
    f.append("end");
    expected += "end";
    ASSERT_EQ(f.commit(), "");
  }
  EXPECT_EQ(slurp(d / "big.bin"), expected);
  fs::remove_all(d);
}

TEST(AtomicFile, DroppedWithoutCommitLeavesTheOldFileAndNoTemporary) {
  const fs::path d = scratch("drop");
  ASSERT_EQ(write_atomic((d / "keep.txt").string(), "old"), "");
  {
    AtomicFile f((d / "keep.txt").string());
    f.append("new, but never committed");
  }
  EXPECT_EQ(slurp(d / "keep.txt"), "old");
  EXPECT_FALSE(fs::exists(d / "keep.txt.tmp"));
  fs::remove_all(d);
}

TEST(AtomicFile, AFolderThatDoesNotExistIsAnErrorNamingTheFile) {
  const std::string e = write_atomic("/no/such/folder/x.txt", "bytes");
  EXPECT_NE(e.find("/no/such/folder/x.txt"), std::string::npos) << e;
}

TEST(ReadFile, ReadsBytesAndRefusesFoldersAndMissingFilesByName) {
  const fs::path d = scratch("read");
  ASSERT_EQ(write_atomic((d / "b.bin").string(), std::string("a\0b", 3)), "");
  std::string out;
  ASSERT_EQ(read_file((d / "b.bin").string(), out), "");
  EXPECT_EQ(out, std::string("a\0b", 3));
  EXPECT_NE(read_file(d.string(), out).find("folder"), std::string::npos);
  EXPECT_NE(read_file((d / "none").string(), out).find("cannot read"), std::string::npos);
  fs::remove_all(d);
}
