// Which file of a served folder a request under /files/ names (view/serve_paths.hpp): files inside are
// served; every traversal, encoded or not, and every symlink out of the folder is refused.

#include "autotelic/view/serve_paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using autotelic::view::percent_decode;
using autotelic::view::served_file;

namespace {

// A served folder with a run inside, a secret beside it, and symlinks in and out.
struct Tree {
  fs::path base, root;
  Tree() {
    base = fs::path(testing::TempDir()) / ("serve-paths-" + std::to_string(getpid()));
    fs::remove_all(base);
    root = base / "served";
    fs::create_directories(root / "seed-1");
    fs::create_directories(base / "outside");
    std::ofstream(root / "seed-1" / "trials.csv") << "trial,score\n1,0.5\n";
    std::ofstream(root / "seed-1" / "a b.txt") << "space";
    std::ofstream(root / ".hidden") << "hidden";
    std::ofstream(base / "secret.txt") << "secret";
    std::ofstream(base / "outside" / "passwd") << "secret";
    fs::create_symlink(base / "outside", root / "link-out");
    fs::create_symlink(base / "secret.txt", root / "secret-link.txt");
    fs::create_symlink(root / "seed-1" / "trials.csv", root / "inside-link.csv");
    root = fs::canonical(root);
  }
  ~Tree() { fs::remove_all(base); }
};

TEST(ServedFile, AFileInsideIsServed) {
  const Tree t;
  EXPECT_EQ(served_file(t.root, "seed-1/trials.csv"), t.root / "seed-1" / "trials.csv");
  EXPECT_EQ(served_file(t.root, "seed-1/a%20b.txt"), t.root / "seed-1" / "a b.txt");
  EXPECT_EQ(served_file(t.root, "inside-link.csv"), t.root / "seed-1" / "trials.csv");
}

TEST(ServedFile, EveryTraversalAndEveryWayOutIsRefused) {
  const Tree t;
  const char* refused[] = {
      "..",
      "../secret.txt",
      "seed-1/../../secret.txt",
      "seed-1/../trials.csv",
      "./seed-1/trials.csv",
      "seed-1/./trials.csv",
      "%2e%2e/secret.txt",
      "%2E%2E/secret.txt",
      "%2e%2e%2fsecret.txt",
      "..%2fsecret.txt",
      "seed-1%2f..%2f..%2fsecret.txt",
      "%252e%252e/secret.txt",
      "%252e%252e%252fsecret.txt",
      "seed-1%252ftrials.csv",
      "..\\secret.txt",
      "..%5csecret.txt",
      "seed-1\\trials.csv",
      "/etc/passwd",
      "%2fetc%2fpasswd",
      "//etc/passwd",
      "seed-1//trials.csv",
      "link-out/passwd",
      "secret-link.txt",
      ".hidden",
      "seed-1",
      "seed-1/",
      "",
      "seed-1/trials.csv%00.png",
      "seed-1/trials.csv\n",
      "%zz",
      "seed-1/trials.csv%2",
      "missing.csv",
  };
  for (const char* path : refused) EXPECT_EQ(served_file(t.root, path), std::nullopt) << path;
}

TEST(PercentDecode, DecodesOnceAndRefusesMalformedEscapes) {
  EXPECT_EQ(percent_decode("a%20b%2F"), "a b/");
  EXPECT_EQ(percent_decode("%252e"), "%2e");
  EXPECT_EQ(percent_decode("%2"), std::nullopt);
  EXPECT_EQ(percent_decode("%g0"), std::nullopt);
}

}  // namespace
