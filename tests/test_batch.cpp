// The pieces of `mdsph batch` that need no processes (engine/app/batch.hpp): the JSON reader of
// run records against the writer's escaping, the parameter table, the settings of a command line
// and the final history values. tests/batch.sh runs whole sweeps.
#include <doctest/doctest.h>

#include <fstream>

#include "engine/app/batch.hpp"
#include "engine/app/json_reader.hpp"
#include "engine/app/run_record.hpp"
#include "engine/core/errors.hpp"
#include "test_util.hpp"

using namespace mdsph;

TEST_CASE("json::parse reads what json_string writes, numbers, nesting; refuses broken text") {
  const std::string tricky = std::string("a\"b\\c\ttab\nnl \x01 Å é", 21);
  const json::Value v = json::parse(
      "{\"s\": " + json_string(tricky) +
          ", \"n\": -1.25e-3, \"i\": 42, \"t\": true, \"f\": false, \"z\": null,"
          " \"a\": [1, [2, {\"k\": \"\\u00c5\\ud83d\\ude00\"}]], \"e\": {}, \"ea\": []}\n",
      "test");
  REQUIRE(v.type == json::Value::Object);
  CHECK(v.find("s")->string == tricky);
  CHECK(v.find("n")->number == -1.25e-3);
  CHECK(v.find("i")->number == 42);
  CHECK(v.find("t")->boolean);
  CHECK(v.find("f")->type == json::Value::Bool);
  CHECK_FALSE(v.find("f")->boolean);
  CHECK(v.find("z")->type == json::Value::Null);
  CHECK(v.find("a")->array[1].array[1].find("k")->string == "Å\xF0\x9F\x98\x80");
  CHECK(v.find("e")->object.empty());
  CHECK(v.find("ea")->array.empty());
  CHECK(v.find("missing") == nullptr);
  for (const char* bad : {"", "{", "{\"a\" 1}", "[1,]", "\"open", "{\"a\": 1} x", "01x", "-", "1.",
                          "1e", "\"\\q\"", "\"\\u12\"", "nul", "[\"\x01\"]"})
    CHECK_THROWS_AS(json::parse(bad, "t.json"), ConfigError);
  CHECK_THROWS_WITH_AS(json::parse("[1, 2", "t.json"),
                       doctest::Contains("t.json: not valid JSON at byte 5"), ConfigError);
  std::string deep(100, '[');
  CHECK_THROWS_WITH_AS(json::parse(deep, "t.json"), doctest::Contains("nested too deeply"),
                       ConfigError);
}

TEST_CASE("batch::read_table: names, rows with their lines, comments; refusals with file:line") {
  const auto dir = test::temp_dir("batch_table");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string good =
      write("good.txt", "# sweep\n\nradius  speed\n15 50\n  20\t50  \n# x\n25 -1e3\n");
  const batch::Table t = batch::read_table(good);
  CHECK(t.names == std::vector<std::string>{"radius", "speed"});
  REQUIRE(t.rows.size() == 3);
  CHECK(t.rows[0].line == 4);
  CHECK(t.rows[1].line == 5);
  CHECK(t.rows[1].values == std::vector<std::string>{"20", "50"});
  CHECK(t.rows[2].line == 7);
  CHECK(t.rows[2].values == std::vector<std::string>{"25", "-1e3"});

  const std::string ragged = write("ragged.txt", "a b\n1 2\n1 2 3\n");
  CHECK_THROWS_WITH_AS(batch::read_table(ragged),
                       doctest::Contains("ragged.txt:3: 3 value(s) for 2 parameter(s) (a b)"),
                       ConfigError);
  CHECK_THROWS_WITH_AS(batch::read_table(write("name.txt", "a 2b\n1 2\n")),
                       doctest::Contains("name.txt:1: '2b' is not a parameter name"), ConfigError);
  CHECK_THROWS_WITH_AS(batch::read_table(write("twice.txt", "a a\n1 2\n")),
                       doctest::Contains("twice.txt:1: parameter 'a' is named twice"), ConfigError);
  CHECK_THROWS_WITH_AS(batch::read_table(write("norows.txt", "a\n# none\n")),
                       doctest::Contains("no rows"), ConfigError);
  CHECK_THROWS_WITH_AS(batch::read_table(write("empty.txt", "\n# none\n")),
                       doctest::Contains("the table is empty"), ConfigError);
  CHECK_THROWS_WITH_AS(batch::read_table((dir / "absent.txt").string()),
                       doctest::Contains("cannot read the table"), ConfigError);
}

TEST_CASE("batch: settings of a command line, row folders, collected values, CSV cells") {
  CHECK(batch::settings_of({"mdsph", "run", "s.lua", "--set", "a=1", "--out", "o", "--set=b=x y",
                            "--steps", "20", "--threads", "2", "--steps=30"}) ==
        std::vector<std::string>{"a=1", "b=x y", "--steps=20", "--steps=30"});
  CHECK(batch::row_folder(1) == "row_001");
  CHECK(batch::row_folder(1234) == "row_1234");
  CHECK(batch::split_list("a,b[x],c", "--collect") == std::vector<std::string>{"a", "b[x]", "c"});
  CHECK_THROWS_AS(batch::split_list("a,,c", "--collect"), ConfigError);

  const auto dir = test::temp_dir("batch_collect");
  std::ofstream(dir / "history.csv")
      << "step,time[ps],depth[A],\"odd,name\"\n0,0,0,1\n10,0.01,0.5,2\n\n";
  const batch::Collected c =
      batch::final_values(dir / "history.csv", {"depth", "time[ps]", "odd,name", "absent"});
  CHECK(c.read);
  CHECK(c.headers == std::vector<std::string>{"depth[A]", "time[ps]", "odd,name", ""});
  CHECK(c.values == std::vector<std::string>{"0.5", "0.01", "2", ""});
  CHECK(c.all.size() == 4);
  CHECK_FALSE(batch::final_values(dir / "none.csv", {"depth"}).read);

  CHECK(batch::csv_cell("plain") == "plain");
  CHECK(batch::csv_cell("a,b") == "\"a,b\"");
  CHECK(batch::csv_cell("say \"x\"") == "\"say \"\"x\"\"\"");
}
