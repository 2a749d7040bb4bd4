#include "sumo_net/xml_text.h"

#include <gtest/gtest.h>

namespace standoff::sumo_net {
namespace {

TEST(XmlEscaped, ReplacesTheAttributeSpecialCharacters) {
  EXPECT_EQ(xmlEscaped(R"(a&b<c>d"e)"), "a&amp;b&lt;c&gt;d&quot;e");
}

TEST(XmlEscaped, LeavesOrdinaryIdsAndPathsAlone) {
  EXPECT_EQ(xmlEscaped("-123#4_0 /tmp/run 1/net.xml"), "-123#4_0 /tmp/run 1/net.xml");
  EXPECT_EQ(xmlEscaped(""), "");
}

}  // namespace
}  // namespace standoff::sumo_net
