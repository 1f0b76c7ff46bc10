#include "rcmsim/run/json_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace rcmsim::run {
namespace {

TEST(JsonWriter, WritesNestedDocumentCompact) {
  JsonWriter w(0);
  w.beginObject().key("a").value(1).key("b").beginArray().value(true).null().value("x").endArray();
  w.key("c").beginObject().endObject().endObject();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[true,null,"x"],"c":{}})");
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteIsNull) {
  JsonWriter w(0);
  const double x = 0.1 + 0.2;
  w.beginArray().value(x).value(std::numeric_limits<double>::quiet_NaN()).endArray();
  const std::string s = w.str();
  const std::string first = s.substr(1, s.find(',') - 1);
  EXPECT_EQ(std::strtod(first.c_str(), nullptr), x);
  EXPECT_NE(s.find("null"), std::string::npos);
}

TEST(JsonWriter, EscapesStrings) {
  EXPECT_EQ(JsonWriter::quote("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
}

TEST(JsonWriter, MisuseThrows) {
  JsonWriter w;
  w.beginObject();
  EXPECT_THROW(w.value(1.0), std::logic_error);  // no key
  EXPECT_THROW(w.str(), std::logic_error);       // not closed
  EXPECT_THROW(w.endArray(), std::logic_error);
}

}  // namespace
}  // namespace rcmsim::run
