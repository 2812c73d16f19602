// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The CGAL-free helpers of arap_deform: all-or-nothing output, the JSON text of the statistics, and
// the strict OFF/OBJ reading that names what CGAL's readers let through.

#include "atomic_output.h"
#include "check_ply_obj.h"
#include "json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <sys/stat.h>

namespace fs = std::filesystem;
using arap_tool::Atomic_output;
using arap_tool::Off_check;

namespace {

class Scratch : public ::testing::Test
{
protected:
  void SetUp() override
  {
    std::string pattern = (fs::temp_directory_path() / "arap_deform_io.XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir = pattern;
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string file(const std::string& name) const { return (dir / name).string(); }

  static std::string read(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

  std::size_t entries() const
  {
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }

  fs::path dir;
};

typedef Scratch Atomic_output_file;

TEST_F(Atomic_output_file, commit_creates_the_file)
{
  {
    Atomic_output out(file("a.off"));
    out.write("hello ");
    out.write("world\n");
    EXPECT_FALSE(fs::exists(file("a.off")));
    out.commit();
  }
  EXPECT_EQ(read(file("a.off")), "hello world\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(Atomic_output_file, commit_replaces_and_keeps_the_permissions)
{
  write(file("a.off"), "old\n");
  ASSERT_EQ(::chmod(file("a.off").c_str(), 0640), 0);
  {
    Atomic_output out(file("a.off"));
    out.write("new\n");
    out.commit();
  }
  EXPECT_EQ(read(file("a.off")), "new\n");
  struct stat st;
  ASSERT_EQ(::stat(file("a.off").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(Atomic_output_file, without_commit_nothing_changes)
{
  write(file("a.off"), "old\n");
  {
    Atomic_output out(file("a.off"));
    out.write("partial");
    out.finish();
    EXPECT_TRUE(fs::exists(out.temporary_path()));
    EXPECT_EQ(out.temporary_path().rfind(file("a.off") + ".tmp.", 0), 0u);
  }
  EXPECT_EQ(read(file("a.off")), "old\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(Atomic_output_file, exception_before_commit_removes_the_temporary)
{
  try
  {
    Atomic_output out(file("b.off"));
    out.write("partial");
    throw std::runtime_error("interrupted");
  }
  catch(const std::runtime_error&)
  {
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(Atomic_output_file, missing_directory_is_a_write_error)
{
  try
  {
    Atomic_output out(file("no/such/dir/a.off"));
    FAIL() << "no exception";
  }
  catch(const arap_tool::Write_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot create a temporary file"), std::string::npos) << e.what();
  }
}

TEST_F(Atomic_output_file, rename_onto_a_directory_fails_and_cleans_up)
{
  fs::create_directory(file("taken.off"));
  fs::path inside = fs::path(file("taken.off")) / "x";
  write(inside.string(), "keep");
  {
    Atomic_output out(file("taken.off"));
    out.write("data");
    EXPECT_THROW(out.commit(), arap_tool::Write_error);
  }
  EXPECT_TRUE(fs::is_directory(file("taken.off")));
  EXPECT_EQ(entries(), 1u);
}

// What the record guarantees beyond nlohmann's defaults: valid JSON whatever bytes a path holds,
// null for what is not a finite number, the keys in the order they were set.
TEST(Stats_json, valid_json_in_the_records_order)
{
  arap_tool::Stats s = arap_tool::Stats::object();
  s["text"] = "quote \" backslash \\ newline \n";
  s["not_utf8"] = std::string("bad \xFF byte, cut \xE2\x82");
  s["nan"] = std::numeric_limits<double>::quiet_NaN();
  s["trace"] = std::vector<double>{0.1, -std::numeric_limits<double>::infinity()};
  s["count"] = std::size_t(5261);
  const std::string text = arap_tool::json_text(s);
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_NE(text.find("\"not_utf8\": \"bad " + fffd + " byte, cut " + fffd + "\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"nan\": null"), std::string::npos) << text;
  const nlohmann::ordered_json back = nlohmann::ordered_json::parse(text);
  EXPECT_TRUE(back["trace"][1].is_null());
  EXPECT_EQ(back["trace"][0].get<double>(), 0.1);
  EXPECT_EQ(back.begin().key(), "text");
  EXPECT_EQ(text.back(), '\n');
}

Off_check off(const std::string& text)
{
  std::istringstream in(text);
  return arap_tool::check_ascii_off(in);
}

const std::string triangle_vertices = "0 0 0\n1 0 0\n0 1 0\n";

TEST(Check_off, well_formed_variants)
{
  EXPECT_EQ(off("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 2\n").result, Off_check::well_formed);
  EXPECT_EQ(off("OFF 3 1 0\n" + triangle_vertices + "3 0 1 2\n").result, Off_check::well_formed);
  EXPECT_EQ(off("# comment\nOFF\n# more\n3 1 0\n\n0 0 0 # inline\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n# end\n").result,
            Off_check::well_formed);
  EXPECT_EQ(off("COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n").result, Off_check::well_formed);
  EXPECT_EQ(off("4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\r\n").result, Off_check::well_formed);
  EXPECT_EQ(off("nOFF 3\n3 1 0\n" + triangle_vertices + "3 0 1 2\n").result, Off_check::well_formed);
  const Off_check c = off("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 2\n");
  EXPECT_EQ(c.vertices, 3u);
  EXPECT_EQ(c.faces, 1u);
}

TEST(Check_off, leaves_unknown_variants_to_cgal)
{
  EXPECT_EQ(off("OFF BINARY\n\x01\x02").result, Off_check::unchecked);
  EXPECT_EQ(off("nOFF 4\n3 1 0\n").result, Off_check::unchecked);
}

void expect_malformed(const std::string& text, std::size_t line, const std::string& problem)
{
  const Off_check c = off(text);
  EXPECT_EQ(c.result, Off_check::malformed) << text;
  EXPECT_EQ(c.line, line) << c.problem;
  EXPECT_NE(c.problem.find(problem), std::string::npos) << c.problem;
}

TEST(Check_off, names_the_problem_and_its_line)
{
  expect_malformed("", 0, "the file is empty");
  expect_malformed("PLY\n", 1, "'PLY' is not an OFF header");
  expect_malformed("XOFF\n", 1, "'XOFF' is not an OFF header");
  expect_malformed("OFF\n3 one 0\n", 2, "header count 'one'");
  expect_malformed("OFF\n3 1\n", 2, "the file ends before the three counts");
  expect_malformed("OFF\n3 1 0 0 0 0\n", 2, "unexpected '0' after the counts");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0\n", 4, "vertex 1 has 2 coordinates instead of 3");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0 NaN\n", 4, "coordinate 'NaN' of vertex 1 is not a finite number");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0 -inf\n", 4, "coordinate '-inf' of vertex 1");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0 1e400\n", 4, "coordinate '1e400' of vertex 1");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0 0,5\n", 4, "coordinate '0,5' of vertex 1");
  expect_malformed("4OFF\n3 1 0\n0 0 0\n", 3, "vertex 0 has 3 coordinates instead of 4");
  expect_malformed("OFF\n3 1 0\n0 0 0\n1 0 0\n", 4, "the file ends after 2 of the 3 vertices");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices, 5, "the file ends after 0 of the 1 faces");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3.0 0 1 2\n", 6, "vertex count '3.0'");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3 0 1\n", 6, "announces 3 vertices but lists 2");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 -2\n", 6, "vertex index '-2'");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 2.0\n", 6, "vertex index '2.0'");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 3\n", 6, "vertex index 3 is out of range");
  expect_malformed("OFF\n3 1 0\n" + triangle_vertices + "3 0 1 2\n3 0 2 1\n", 7,
                   "unexpected data after the 3 vertices and 1 face the header declares");
}

Off_check obj(const std::string& text)
{
  std::istringstream in(text);
  return arap_tool::check_obj(in);
}

TEST(Check_obj, accepts_what_cgal_reads_right)
{
  EXPECT_EQ(obj("# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 # comment\n").result,
            Off_check::well_formed);
  EXPECT_EQ(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n").result, Off_check::well_formed);
  EXPECT_EQ(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\ng group\nusemtl m\nf 1/1 2/2 3/3\n").result, Off_check::well_formed);
}

TEST(Check_obj, names_what_cgal_misreads)
{
  auto expect = [](const std::string& text, std::size_t line, const std::string& problem) {
    const Off_check c = obj(text);
    EXPECT_EQ(c.result, Off_check::malformed) << text;
    EXPECT_EQ(c.line, line) << c.problem;
    EXPECT_NE(c.problem.find(problem), std::string::npos) << c.problem;
  };
  expect("v 0 0 0\nv 1 nan 0\n", 2, "coordinate 'nan' of vertex 1 is not a finite number");
  expect("v 0 0\n", 1, "vertex 0 has 2 coordinates instead of 3");
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.5\n", 4, "vertex reference '3.5'");
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "vertex index 0 is invalid");
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "vertex index 4 refers to a vertex not defined before it");
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", 4, "vertex index -4 refers to a vertex not defined");
  expect("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\n", 4, "relative (negative) vertex indices");
}

} // namespace
