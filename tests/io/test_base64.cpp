// Base64 of the report's data URIs: the test vectors of RFC 4648, section 10, and bytes above 127.

#include <gtest/gtest.h>

#include "io/base64.hpp"

namespace wearplace {
namespace {

TEST(Base64, KnownVectors) {
  EXPECT_EQ(io::base64(""), "");
  EXPECT_EQ(io::base64("f"), "Zg==");
  EXPECT_EQ(io::base64("fo"), "Zm8=");
  EXPECT_EQ(io::base64("foo"), "Zm9v");
  EXPECT_EQ(io::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(io::base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

}  // namespace
}  // namespace wearplace
