// The readers of the Botsch08 benchmark's selection (.sel) and handle transform (.def) files
// (ARAP/IO/Botsch08.h): what they accept, and the file, line and reason of what they refuse. The
// readers need Eigen only, and so does this test.
#include <ARAP/IO/Botsch08.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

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

} // namespace
