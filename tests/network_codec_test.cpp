// The saved network's bytes (learn/network_codec.hpp): round trips, damaged and foreign bytes, the numeric
// guard's scan.

#include "autotelic/learn/network_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "autotelic/core/rng.hpp"
#include "test_support.hpp"

using namespace autotelic;
using namespace autotelic::learn;

namespace {

// A network of the paper's shape whose weights and momentum terms are all set (seeded).
Srn filled_network(std::uint64_t seed) {
  core::Rng init(seed, core::Stream::kNetworkInit);
  Srn net = make_srn(SrnParams{}, init);
  core::Rng more(seed + 100);
  for (float& v : net.dw.w_h_p) v = static_cast<float>(more.uniform(-0.01, 0.01));
  return net;
}

}  // namespace

TEST(NetworkCodec, RoundTripGivesTheSameWeightsAndBytes) {
  const Srn net = filled_network(6);
  const std::string bytes = encode_network(net);
  Srn back;
  std::string error;
  ASSERT_TRUE(decode_network(bytes, back, error)) << error;
  EXPECT_EQ(back.w.w_s_h, net.w.w_s_h);
  EXPECT_EQ(back.w.b_p, net.w.b_p);
  EXPECT_EQ(back.dw.w_h_p, net.dw.w_h_p);
  EXPECT_EQ(back.params.hidden, net.params.hidden);
  EXPECT_EQ(encode_network(back), bytes);
}

TEST(NetworkCodec, AppendEmbedsTheSameBytes) {
  const Srn net = filled_network(2);
  core::ByteWriter out;
  out.put<std::uint32_t>(7);
  append_network(net, out);
  EXPECT_EQ(out.bytes().substr(4), encode_network(net));
}

TEST(NetworkCodec, HundredsOfDamagedNetworksAreRefusedWithAMessage) {
  const std::string good = encode_network(filled_network(6));
  core::Rng rng(23);
  for (int i = 0; i < 300; ++i) {
    Srn net;
    std::string error;
    EXPECT_FALSE(decode_network(testing_support::damaged(good, i, rng), net, error)) << "case " << i;
    EXPECT_FALSE(error.empty());
  }
  Srn net;
  std::string error;
  EXPECT_FALSE(decode_network("hello, world", net, error));
  EXPECT_FALSE(decode_network("", net, error));
}

TEST(NetworkCodec, AnotherFormatVersionIsRefusedByNumber) {
  std::string bytes = encode_network(filled_network(1));
  bytes[8] = static_cast<char>(kNetworkFormatExtra + 1);
  const std::uint64_t sum = core::checksum64(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof sum);  // a whole file of another version
  Srn net;
  std::string error;
  EXPECT_FALSE(decode_network(bytes, net, error));
  EXPECT_NE(error.find("format version"), std::string::npos) << error;
}

TEST(NumericGuard, NamesTheFirstNonFiniteTensor) {
  Srn net = filled_network(3);
  EXPECT_EQ(first_non_finite_tensor(net), "");
  net.w.w_h_p[17] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(first_non_finite_tensor(net), "w_h_p");
  net.w.w_c_h[3] = std::nanf("");
  EXPECT_EQ(first_non_finite_tensor(net), "w_c_h");  // weights are scanned in SrnTensors order
}

namespace {

std::uint32_t version_of(const std::string& bytes) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, sizeof v);
  return v;
}

Srn network_with_value(std::uint64_t seed) {
  SrnParams p;
  p.value = 1;
  core::Rng init(seed, core::Stream::kNetworkInit);
  Srn net = make_srn(p, init);
  core::Rng more(seed + 100);
  for (float& v : net.w.w_h_v) v = static_cast<float>(more.uniform(-1, 1));
  net.w.b_v[0] = 0.25f;
  return net;
}

}  // namespace

// A network without a value unit (every crbp run) keeps the bytes of earlier builds: version 2, six sizes.
TEST(NetworkCodec, WithoutAValueUnitTheFileIsVersionTwo) {
  const Srn net = filled_network(6);
  const std::string bytes = encode_network(net);
  EXPECT_EQ(version_of(bytes), kNetworkFormatNoValue);
  const std::size_t per_set = (1 + 400 + 30 + 1) * 30 + (30 + 1) * (8 + 400);
  EXPECT_EQ(bytes.size(), 8 + 4 + 4 + 6 * 4 + 3 * 4 + 2 * per_set * 4 + 8);
}

TEST(NetworkCodec, AValueUnitIsVersionThreeAndRoundTrips) {
  const Srn net = network_with_value(3);
  const std::string bytes = encode_network(net);
  EXPECT_EQ(version_of(bytes), kNetworkFormatVersion);
  Srn back;
  std::string error;
  ASSERT_TRUE(decode_network(bytes, back, error)) << error;
  EXPECT_EQ(back.params.value, 1);
  EXPECT_EQ(back.w.w_h_v, net.w.w_h_v);
  EXPECT_EQ(back.w.b_v, net.w.b_v);
  EXPECT_EQ(back.w.w_s_h, net.w.w_s_h);
  EXPECT_EQ(encode_network(back), bytes);
}

TEST(NetworkCodec, DamagedVersionThreeNetworksAreRefused) {
  const std::string good = encode_network(network_with_value(4));
  core::Rng rng(29);
  for (int i = 0; i < 100; ++i) {
    Srn net;
    std::string error;
    EXPECT_FALSE(decode_network(testing_support::damaged(good, i, rng), net, error)) << "case " << i;
  }
}

TEST(NumericGuard, ScansTheValueUnit) {
  Srn net = network_with_value(5);
  net.w.w_h_v[2] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(first_non_finite_tensor(net), "w_h_v");
}

namespace {

// A mobile robot's network (docs/how-to/drives.md): Min of 2 units (turn, drive), Mout of 16 bits.
Srn mobile_network(std::uint64_t seed, int value) {
  SrnParams p;
  p.motor_in = 2;
  p.motor_out = 16;
  p.value = value;
  core::Rng init(seed, core::Stream::kNetworkInit);
  Srn net = make_srn(p, init);
  core::Rng more(seed + 100);
  for (float& v : net.dw.w_min_h) v = static_cast<float>(more.uniform(-0.01, 0.01));
  for (float& v : net.dw.w_h_mout) v = static_cast<float>(more.uniform(-0.01, 0.01));
  return net;
}

std::int32_t size_at(const std::string& bytes, int k) {
  std::int32_t v = 0;
  std::memcpy(&v, bytes.data() + 16 + 4 * k, sizeof v);
  return v;
}

}  // namespace

TEST(NetworkCodec, AMobileNetworkRoundTripsWithItsMotorSizes) {
  for (int value : {0, 1}) {
    const Srn net = mobile_network(8, value);
    const std::string bytes = encode_network(net);
    EXPECT_EQ(size_at(bytes, 0), 2);   // motor_in
    EXPECT_EQ(size_at(bytes, 4), 16);  // motor_out
    Srn back;
    std::string error;
    ASSERT_TRUE(decode_network(bytes, back, error)) << error;
    EXPECT_EQ(back.params.motor_in, 2);
    EXPECT_EQ(back.params.motor_out, 16);
    EXPECT_EQ(back.params.value, value);
    EXPECT_EQ(back.w.w_min_h, net.w.w_min_h);
    EXPECT_EQ(back.dw.w_min_h, net.dw.w_min_h);
    EXPECT_EQ(back.w.w_h_mout, net.w.w_h_mout);
    EXPECT_EQ(back.dw.w_h_mout, net.dw.w_h_mout);
    EXPECT_EQ(back.w.b_mout, net.w.b_mout);
    EXPECT_EQ(encode_network(back), bytes);
  }
}

TEST(NetworkCodec, DamagedMobileNetworksAreRefused) {
  const std::string good = encode_network(mobile_network(9, 0));
  core::Rng rng(31);
  for (int i = 0; i < 100; ++i) {
    Srn net;
    std::string error;
    EXPECT_FALSE(decode_network(testing_support::damaged(good, i, rng), net, error)) << "case " << i;
  }
}

TEST(NetworkCodec, ThreeMotorInputsAreRefusedByName) {
  std::string bytes = encode_network(filled_network(1));
  const std::int32_t three = 3;
  std::memcpy(bytes.data() + 16, &three, sizeof three);
  const std::uint64_t sum = core::checksum64(std::string_view(bytes).substr(0, bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof sum);
  Srn net;
  std::string error;
  EXPECT_FALSE(decode_network(bytes, net, error));
  EXPECT_NE(error.find("motor input bank must have 1 or 2 units (got 3)"), std::string::npos) << error;
}

// The paper's network (motor_in 1, motor_out 8) keeps the bytes of the builds before the mobile robot:
// the hash of a seeded network's file, pinned on the build before it.
TEST(NetworkCodec, ThePapersNetworkKeepsItsBytes) {
  const std::string bytes = encode_network(filled_network(6));
  EXPECT_EQ(size_at(bytes, 0), 1);
  EXPECT_EQ(size_at(bytes, 4), 8);
  const std::uint64_t h = core::fnv1a64(bytes);
  EXPECT_EQ(h, 0xfd0f68288045be35ULL) << std::hex << h;
}
