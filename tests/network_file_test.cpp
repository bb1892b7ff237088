// network.bin on disk (io/network_file.hpp): written atomically, read back, bad paths named.

#include "autotelic/io/network_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "autotelic/core/rng.hpp"
#include "autotelic/io/atomic_file.hpp"
#include "test_support.hpp"

using namespace autotelic;
namespace fs = std::filesystem;

TEST(NetworkFile, SaveThenLoadGivesTheSameBytes) {
  core::Rng init(4, core::Stream::kNetworkInit);
  const learn::Srn net = learn::make_srn(learn::SrnParams{}, init);
  const fs::path path = fs::path(testing::TempDir()) / ("network-" + std::to_string(getpid()) + ".bin");
  ASSERT_EQ(io::save_network(path.string(), net), "");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  EXPECT_EQ(testing_support::slurp(path), learn::encode_network(net));
  learn::Srn back;
  ASSERT_EQ(io::load_network(path.string(), back), "");
  EXPECT_EQ(learn::encode_network(back), learn::encode_network(net));
  fs::remove(path);
}

TEST(NetworkFile, MissingOrForeignFilesAreNamedInTheError) {
  learn::Srn net;
  const std::string missing = "/no/such/folder/network.bin";
  EXPECT_NE(io::load_network(missing, net).find(missing), std::string::npos);
  const fs::path path = fs::path(testing::TempDir()) / ("foreign-" + std::to_string(getpid()) + ".bin");
  ASSERT_EQ(io::write_atomic(path.string(), "not a network"), "");
  const std::string e = io::load_network(path.string(), net);
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  EXPECT_NE(e.find("not an autotelic network"), std::string::npos) << e;
  fs::remove(path);
}
