// Tests of meshimprove's OFF reader (apps/meshimprove/off_reader.h) on the
// variants of the format and on the malformed files it must refuse with a
// message, without CGAL: the reader is header-only and generic in its point type.
#include "off_reader.h"
#include "reader_test_soup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using reader_test::Soup;

Soup read(const std::string& text)
{
  Soup s;
  meshimprove::read_OFF_checked(text, s.points, s.polygons);
  return s;
}

// The message read() fails with; empty when it does not fail.
std::string error_of(const std::string& text)
{
  try
  {
    read(text);
  }
  catch(const meshimprove::Off_error& e)
  {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return std::string();
}

void expect_error(const std::string& text, const std::vector<std::string>& parts)
{
  const std::string message = error_of(text);
  ASSERT_FALSE(message.empty()) << "accepted: " << text;
  for(const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

const char* const square = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

void expect_square(const Soup& s, double scale = 1)
{
  ASSERT_EQ(s.points.size(), 4u);
  ASSERT_EQ(s.polygons.size(), 2u);
  EXPECT_DOUBLE_EQ(s.points[2].x, scale);
  EXPECT_DOUBLE_EQ(s.points[2].y, scale);
  EXPECT_DOUBLE_EQ(s.points[2].z, 0);
  EXPECT_EQ(s.polygons[1], (std::vector<std::size_t>{0, 2, 3}));
}

void put_int(std::string& b, std::int32_t v)
{
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  for(int k = 3; k >= 0; --k) b += char((u >> (8 * k)) & 0xff);
}

void put_float(std::string& b, float f)
{
  std::int32_t i;
  std::memcpy(&i, &f, 4);
  put_int(b, i);
}

std::string binary_square(bool colour_counts)
{
  std::string b = "OFF BINARY\n";
  put_int(b, 4);
  put_int(b, 2);
  put_int(b, 0);
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put_float(b, c);
  for(const auto& face : {std::vector<int>{0, 1, 2}, std::vector<int>{0, 2, 3}})
  {
    put_int(b, 3);
    for(int v : face) put_int(b, v);
    if(colour_counts)
    {
      put_int(b, 3);
      for(float c : {0.5f, 0.5f, 0.5f}) put_float(b, c);
    }
  }
  return b;
}

} // namespace

TEST(OffReader, PlainCommentsAndBlankLines)
{
  expect_square(read(square));
  expect_square(read("# a square\nOFF # keyword\n\n4 2\n0 0 0\n1 0 0 # corner\n1 1 0\n\n0 1 0\n3 0 1 2\n3 0 2 3"));
  // Counts on the keyword's line, numbers with a sign or an exponent.
  expect_square(read("OFF 4 2 0\n0 0 0\n+1 0 0\n1e0 1 -0\n0 1 0\n3 0 1 2\n3 0 2 3\n"));
}

TEST(OffReader, Variants)
{
  // Colours and normals after the coordinates, a colour after a face.
  expect_square(read("CNOFF\n4 2 0\n0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 0 255 0\n1 1 0 0 0 1 1 1 1\n0 1 0 0 0 1 "
                     "0.1 0.2 0.3 1\n3 0 1 2 255 0 0\n3 0 2 3 4\n"));
  expect_square(read("STOFF\n4 2 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n3 0 1 2\n3 0 2 3\n"));
  // Homogeneous: divided by w.
  expect_square(read("4OFF\n4 2 0\n0 0 0 2\n4 0 0 2\n4 4 0 2\n0 4 0 2\n3 0 1 2\n3 0 2 3\n"), 2);
  // Two dimensions: a plane mesh, z = 0; four: the fourth is dropped.
  expect_square(read("nOFF\n2\n4 2 0\n0 0\n1 0\n1 1\n0 1\n3 0 1 2\n3 0 2 3\n"));
  expect_square(read("nOFF 4 4 2 0\n0 0 0 7\n1 0 0 7\n1 1 0 7\n0 1 0 7\n3 0 1 2\n3 0 2 3\n"));
  // Faces of other sizes, isolated vertices.
  const Soup s = read("OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n9 9 9\n4 0 1 2 3\n");
  EXPECT_EQ(s.points.size(), 5u);
  EXPECT_EQ(s.polygons[0].size(), 4u);
}

TEST(OffReader, Binary)
{
  expect_square(read(binary_square(true)));
  // Without the colour counts, the second face's size is taken for the
  // first face's colour count, and the end of the file says so.
  expect_error(binary_square(false), {"announces 2 faces", "has 1"});
  std::string cut = binary_square(true);
  cut.resize(cut.size() - 1);
  expect_error(cut, {"polygon 1", "colour"});
  expect_error(binary_square(true).substr(0, 11 + 12 + 20), {"announces 4 vertices", "has 1"});
  std::string negative = "OFF BINARY\n";
  put_int(negative, -1);
  put_int(negative, 2);
  put_int(negative, 0);
  expect_error(negative, {"bad vertex count -1"});
  std::string huge_face = "OFF BINARY\n";
  put_int(huge_face, 0);
  put_int(huge_face, 1);
  put_int(huge_face, 0);
  put_int(huge_face, 1 << 30);
  expect_error(huge_face, {"polygon 0", "bad vertex count"});
  expect_error(std::string("COFF BINARY\n") + std::string(12, '\0'), {"binary OFF", "colours"});
}

TEST(OffReader, RefusesWithAReason)
{
  expect_error("", {"nothing but blank lines"});
  expect_error("# only a comment\n\n", {"nothing but blank lines"});
  expect_error("this is not a mesh\n", {"not an OFF file", "'this'"});
  expect_error("3 1 0\n0 0 0\n", {"not an OFF file"});
  expect_error(std::string("OFF\xEC" "3 1 0\n"), {"not an OFF file", "'OFF\\xEC3'"});
  expect_error("SKEL\n2 0\n0 0 0\n1 1 1\n", {"SKEL"});
  expect_error("OFF\n", {"ends before its vertex count"});
  expect_error("OFF\n4\n", {"ends before its face count"});
  expect_error("OFF\n-4 2 0\n", {"bad vertex count '-4'"});
  expect_error("OFF\n4 x 0\n", {"bad face count 'x'"});
  expect_error("OFF\n99999999999999999999999 1 0\n", {"bad vertex count"});
  expect_error("nOFF\n0\n1 0 0\n", {"dimension 0"});
  // Counts the file cannot hold: refused at the end of the file, with nothing
  // reserved for them (the fuzzer's out-of-memory inputs).
  expect_error("OFF 3 111111111 11", {"announces 3 vertices", "has 0"});
  expect_error("OFF\n2000000000 2000000000 0\n0 0 0\n", {"announces 2000000000 vertices", "has 1"});
  expect_error("OFF\n3 111111111 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", {"announces 111111111 faces", "has 1"});
  expect_error("OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", {"vertex 0", "fewer than 3"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", {"vertex 1", "not a finite number"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e999 0\n3 0 1 2\n", {"vertex 2", "not a finite number"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 z\n3 0 1 2\n", {"vertex 2", "'z' is not a number"});
  expect_error("4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", {"vertex 0", "weight 0"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-110 0 1 2\n", {"polygon 0", "bad vertex count '-110'"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000000 0 1 2\n", {"polygon 0", "bad vertex count"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1e300\n", {"polygon 0", "'1e300' is not a vertex index"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1-1\n", {"polygon 0", "'1-1'"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", {"polygon 0 refers to vertex 3", "only 3 vertices"});
  expect_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", {"polygon 0", "'-1' is not a vertex index"});
}
