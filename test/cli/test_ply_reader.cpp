// Tests of meshimprove's PLY reader (apps/meshimprove/ply_reader.h): ASCII and
// both binary encodings, skipped elements and properties, and the malformed
// files it must refuse with a one-line message. No CGAL.
#include "ply_reader.h"
#include "reader_test_soup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using reader_test::Soup;

Soup read(const std::string& bytes)
{
  Soup s;
  meshimprove::read_PLY_checked(bytes, s.points, s.polygons);
  return s;
}

void expect_error(const std::string& bytes, const std::vector<std::string>& parts)
{
  std::string message;
  try
  {
    read(bytes);
  }
  catch(const meshimprove::Ply_error& e)
  {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "accepted: " << bytes;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for(const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

void expect_square(const Soup& s)
{
  ASSERT_EQ(s.points.size(), 4u);
  ASSERT_EQ(s.polygons.size(), 2u);
  EXPECT_DOUBLE_EQ(s.points[2].x, 1);
  EXPECT_DOUBLE_EQ(s.points[2].y, 1);
  EXPECT_DOUBLE_EQ(s.points[2].z, 0.5);
  EXPECT_EQ(s.polygons[1], (std::vector<std::size_t>{0, 2, 3}));
}

const std::string ascii_header = "ply\nformat ascii 1.0\ncomment a square\nelement vertex 4\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 2\n"
                                 "property list uchar int vertex_indices\nend_header\n";
const std::string ascii_body = "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2 3\n";

// Appends `v` as `size` bytes, in the byte order of `big`.
template <class T>
void put(std::string& b, T v, bool big)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T)); // this machine is little endian (x86, arm64)
  for(std::size_t k = 0; k < sizeof(T); ++k) b += char(bytes[big ? sizeof(T) - 1 - k : k]);
}

// A binary square with a normal per vertex (double), a colour per face
// (uchar), and an element the reader does not know, before the faces.
std::string binary_square(bool big)
{
  std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "property double nx\nelement material 1\nproperty list int short values\n"
                  "element face 2\nproperty uchar red\nproperty list uchar uint vertex_indices\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}};
  for(const auto& p : xyz)
  {
    for(float c : p) put(b, c, big);
    put(b, 0.25, big);
  }
  put(b, std::int32_t(2), big);
  put(b, std::int16_t(-7), big);
  put(b, std::int16_t(9), big);
  for(const auto& face : {std::vector<std::uint32_t>{0, 1, 2}, std::vector<std::uint32_t>{0, 2, 3}})
  {
    put(b, std::uint8_t(200), big);
    put(b, std::uint8_t(3), big);
    for(std::uint32_t v : face) put(b, v, big);
  }
  return b;
}

} // namespace

TEST(PlyReader, Ascii)
{
  expect_square(read(ascii_header + ascii_body));
  // CRLF line ends, values spread over lines, integer coordinates.
  std::string crlf = ascii_header + "0 0\n0 1 0 0 1 1 0.5 0 1 0 3 0 1 2 3 0 2 3";
  for(std::size_t at = 0; (at = crlf.find('\n', at)) != std::string::npos; at += 2) crlf.insert(at, "\r");
  expect_square(read(crlf));
  std::string ints = ascii_header;
  ints.replace(ints.find("float z"), 7, "int z");
  EXPECT_EQ(read(ints + "0 0 0\n1 0 0\n1 1 -2\n0 1 0\n3 0 1 2\n3 0 2 3\n").points[2].z, -2);
}

TEST(PlyReader, Binary)
{
  expect_square(read(binary_square(false)));
  expect_square(read(binary_square(true)));
}

TEST(PlyReader, RefusesWithAReason)
{
  expect_error("", {"not a PLY file"});
  expect_error("plx\n", {"not a PLY file"});
  // The fuzzer's find: a property before any element (CGAL's reader read past a vector's end).
  expect_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n", {"header line 3", "before any element"});
  expect_error("ply\nformat ascii 1.0\nelement vertex 0\n", {"no end_header"});
  expect_error("ply\nelement vertex 0\nend_header\n", {"no format"});
  expect_error("ply\nformat ebcdic 1.0\nend_header\n", {"unknown format 'ebcdic'"});
  expect_error("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", {"header line 3", "count"});
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", {"bad property"});
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
               {"no x, y and z"});
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty int vertex_indices\nend_header\n0 0 0\n0\n",
               {"no vertex_indices list"});
  expect_error("ply\nformat ascii 1.0\nbanana\nend_header\n", {"unexpected 'banana'"});
  // Counts and sizes the file cannot hold: nothing is reserved for them.
  std::string huge = ascii_header;
  huge.replace(huge.find("vertex 4"), 8, "vertex 4000000000000");
  expect_error(huge + ascii_body, {"announces 4000000000000 vertex elements", "has 6"});
  expect_error(ascii_header + "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n200 0 1 2\n3 0 2 3\n", {"face 0", "bad list size"});
  std::string big_list = binary_square(false);
  big_list[big_list.size() - 13] = char(255); // the second face's size
  expect_error(big_list, {"face 1", "bad list size"});
  expect_error(ascii_header + "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2 4\n",
               {"polygon 1 refers to vertex 4", "only 4 vertices"});
  expect_error(ascii_header + "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 -2 3\n", {"face 1", "-2 is not a vertex index"});
  expect_error(ascii_header + "0 0 0\n1 nan 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2 3\n", {"vertex 1", "not a finite number"});
  expect_error(ascii_header + "0 0 0\n1 x 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2 3\n", {"vertex 1", "'x' is not a number"});
  expect_error(ascii_header + "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2", {"face 1", "bad list size 3"});
  expect_error(ascii_header + "0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n", {"announces 2 face elements", "has 1"});
  std::string cut = binary_square(true);
  cut.resize(cut.size() - 2);
  expect_error(cut, {"face 1", "bad list size 3"});
  cut.resize(cut.size() - 12);
  expect_error(cut, {"announces 2 face elements", "has 1"});
}
