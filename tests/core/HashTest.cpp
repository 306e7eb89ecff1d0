// The content hash (FNV-1a 64) that names maps in policy and plan files and pins golden match records.
#include <gtest/gtest.h>

#include "core/common/Hash.h"

using namespace eurosim;

TEST(Hash, ContentHashIsStableAndSensitive) {
  EXPECT_EQ(content_hash(""), "cbf29ce484222325");
  EXPECT_EQ(content_hash("a"), "af63dc4c8601ec8c");  // the published FNV-1a 64 test vector
  EXPECT_NE(content_hash("a"), content_hash("b"));
  EXPECT_EQ(content_hash("eurosim").size(), 16u);
}
