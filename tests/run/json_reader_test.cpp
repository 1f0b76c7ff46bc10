#include "rcmsim/run/json_reader.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "rcmsim/run/json_writer.hpp"

namespace rcmsim::run {
namespace {

TEST(FlatJson, ReadsBackWhatTheWriterWrote) {
  JsonWriter w;
  w.beginObject();
  w.key("a").beginObject();
  w.key("x").value(0.1 + 0.2);  // not representable in few digits: must come back to the bit
  w.key("n").null();
  w.key("s").value(std::string("say \"hi\"\n"));
  w.key("b").value(true);
  w.endObject();
  w.key("list").beginArray();
  w.value(1.5);
  w.value(std::string("two"));
  w.endArray();
  w.endObject();
  const FlatJson j = FlatJson::parse(w.str(), "t.json");
  ASSERT_TRUE(j.number("a.x"));
  EXPECT_EQ(*j.number("a.x"), 0.1 + 0.2);
  EXPECT_TRUE(j.has("a.n"));
  EXPECT_FALSE(j.number("a.n"));
  EXPECT_EQ(*j.text("a.s"), "say \"hi\"\n");
  EXPECT_EQ(*j.text("a.b"), "true");
  EXPECT_EQ(*j.number("list.0"), 1.5);
  EXPECT_EQ(*j.text("list.1"), "two");
  EXPECT_FALSE(j.has("a.missing"));
}

TEST(FlatJson, SyntaxErrorsNameTheSourceAndOffset) {
  try {
    FlatJson::parse("{\"a\": 1,, }", "bad.json");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON at offset"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FlatJson::parse("{\"a\": 1} x", "t"), std::runtime_error);
  EXPECT_THROW(FlatJson::parse("{\"a\": \"open", "t"), std::runtime_error);
  EXPECT_THROW(FlatJson::readFile("/nonexistent/metrics.json"), std::runtime_error);
}

}  // namespace
}  // namespace rcmsim::run
