// The little-endian byte writer and reader of every file format (core/bytes.hpp).

#include "autotelic/core/bytes.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

using namespace autotelic::core;

TEST(Bytes, ValuesReadBackInOrder) {
  ByteWriter out;
  out.put<std::uint32_t>(0xdeadbeef);
  out.put<double>(-2.5);
  out.put<std::int8_t>(-3);
  out.put_bytes("abc");
  out.put_floats({1.0f, 2.0f});
  ByteReader in(out.bytes());
  std::uint32_t u = 0;
  double d = 0;
  std::int8_t i = 0;
  std::string_view s;
  std::vector<float> f(2);
  ASSERT_TRUE(in.get(u) && in.get(d) && in.get(i) && in.get_bytes(s, 10) && in.get_floats(f));
  EXPECT_EQ(u, 0xdeadbeefu);
  EXPECT_EQ(d, -2.5);
  EXPECT_EQ(i, -3);
  EXPECT_EQ(s, "abc");
  EXPECT_EQ(f, (std::vector<float>{1.0f, 2.0f}));
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(Bytes, IsLittleEndianOnDisk) {
  ByteWriter out;
  out.put<std::uint32_t>(0x01020304);
  EXPECT_EQ(out.bytes(), std::string("\x04\x03\x02\x01", 4));
}

TEST(Bytes, ReadsPastTheEndFailAndLeaveTheValueAlone) {
  const std::string three = "abc";
  ByteReader in(three);
  std::uint32_t v = 7;
  EXPECT_FALSE(in.get(v));
  EXPECT_EQ(v, 7u);
  std::string_view s;
  ByteWriter w;
  w.put_bytes("toolong");
  ByteReader limited(w.bytes());
  EXPECT_FALSE(limited.get_bytes(s, 3));  // longer than allowed
  char buf[4];
  EXPECT_FALSE(in.take(buf, 4));
  EXPECT_TRUE(in.take(buf, 3));
}

TEST(Bytes, BlocksRecordTheirLength) {
  ByteWriter out;
  const std::size_t b = out.begin_block();
  out.put<std::uint16_t>(1);
  out.put<std::uint16_t>(2);
  out.end_block(b);
  ByteReader in(out.bytes());
  std::string_view block;
  ASSERT_TRUE(in.get_bytes(block, 100));
  EXPECT_EQ(block.size(), 4u);
}

// An empty tensor (a network without a value unit) writes and reads nothing; its data() may be null, which
// memcpy must not be given (UBSan found it).
TEST(Bytes, EmptyFloatsWriteAndReadNothing) {
  autotelic::core::ByteWriter out;
  out.put_floats(std::vector<float>{});
  out.put<std::uint32_t>(7);
  EXPECT_EQ(out.bytes().size(), 4u);
  autotelic::core::ByteReader in(out.bytes());
  std::vector<float> none;
  EXPECT_TRUE(in.get_floats(none));
  std::uint32_t seven = 0;
  EXPECT_TRUE(in.get(seven));
  EXPECT_EQ(seven, 7u);
}
