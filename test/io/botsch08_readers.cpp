// The readers of the Botsch08 benchmark's selection (.sel) and handle transform (.def) files
// (ARAP/IO/Botsch08.h), and of the tool's rigidity and point handle files: what they accept, and the file, line and reason of what they refuse. The
// readers need Eigen only, and so does this test.
#include <ARAP/IO/Botsch08.h>
#include <ARAP/IO/Point_handle_file.h>
#include <ARAP/IO/Weight_file.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

template <class F>
std::string format_error(const F& f)
{
  try
  {
    f();
  }
  catch(const ARAP::IO::Format_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(Readers, selection)
{
  std::istringstream good("# comment\n# 3 vertices\n0\n1\n2\n");
  const auto s = ARAP::IO::read_selection(good, 3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[2], ARAP::IO::Selection_status::control);
  EXPECT_NE(format_error([] { std::istringstream in("0\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("2 vertex statuses for a mesh of 3"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n1\n1\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("x.sel:4"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n3\n1\n"); ARAP::IO::read_selection(in, 3, "x.sel"); }).find("'3'"), std::string::npos);
  EXPECT_NE(format_error([] { std::istringstream in("0\n-1\n1\n"); ARAP::IO::read_selection(in, 3); }).find("is not 0"), std::string::npos);
  EXPECT_NE(format_error([] { ARAP::IO::read_selection("/nonexistent/x.sel"); }).find("cannot open"), std::string::npos);
}

TEST(Readers, transform)
{
  std::istringstream good("# t\n1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 0 1\n");
  const Eigen::Matrix4d m = ARAP::IO::read_transform(good);
  EXPECT_EQ(m(1, 3), 2.0);
  auto error = [](const std::string& text) {
    return format_error([&] { std::istringstream in(text); ARAP::IO::read_transform(in, "x.def"); });
  };
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n").find("8 numbers"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 x 2\n0 0 1 3\n0 0 0 1\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 nan\n0 0 1 3\n0 0 0 1\n").find("not finite"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 0 0 2\n0 0 1 3\n0 0 0 1\n").find("singular"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 0 1\n").find("0 0 0 1"), std::string::npos);
  EXPECT_NE(error("1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 0 1 5\n").find("more than"), std::string::npos);
}

TEST(Readers, vertex_weights)
{
  std::istringstream good("# rigidity\n1 0.5\n\n0 2e3\n");
  EXPECT_EQ(ARAP::IO::read_vertex_weights(good, 4, "w"), (std::vector<double>{1, 0.5, 0, 2000}));
  auto error = [](const std::string& text, std::size_t n) {
    return format_error([&] {
      std::istringstream in(text);
      ARAP::IO::read_vertex_weights(in, n, "w");
    });
  };
  EXPECT_EQ(error("1 -1\n", 2), "w:1: weight '-1' is not a finite non-negative number");
  EXPECT_EQ(error("# c\n1 nan\n", 2), "w:2: weight 'nan' is not a finite non-negative number");
  EXPECT_EQ(error("1 x\n", 2), "w:1: 'x' is not a number");
  EXPECT_EQ(error("1\n", 2), "w: 1 weights for a mesh of 2 vertices");
  EXPECT_EQ(error("1 1 1\n", 2), "w:1: more weights than the mesh's 2 vertices");
}

TEST(Readers, point_handles)
{
  std::istringstream good("# face b0 b1 b2 x y z weight\n1 0.25 0.25 0.5 1 2 3 10\n");
  const auto h = ARAP::IO::read_point_handles(good, 2, "p");
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].face, 1u);
  EXPECT_EQ(h[0].b[2], 0.5);
  EXPECT_EQ(h[0].target[1], 2.0);
  EXPECT_EQ(h[0].weight, 10.0);
  auto error = [](const std::string& text) {
    return format_error([&] {
      std::istringstream in(text);
      ARAP::IO::read_point_handles(in, 2, "p");
    });
  };
  EXPECT_EQ(error("2 1 0 0 0 0 0 1\n"), "p:1: face 2 is not a face index below the mesh's 2 faces");
  EXPECT_EQ(error("0.5 1 0 0 0 0 0 1\n").find("p:1: face 0.5"), 0u);
  EXPECT_EQ(error("0 0.5 0.5 0.1 0 0 0 1\n").find("p:1: the barycentric coordinates sum to 1.1"), 0u);
  EXPECT_EQ(error("0 1 0 0 0 0 0 -1\n"), "p:1: the weight must be positive");
  EXPECT_EQ(error("0 1 0 0 0 0\n"), "p:1: 6 numbers where 'face b0 b1 b2 x y z weight' needs 8");
  EXPECT_EQ(error("0 1 0 0 inf 0 0 1\n"), "p:1: a number is not finite");
}

} // namespace
