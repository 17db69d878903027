// The point and soup types the reader tests (test_off_reader.cpp,
// test_ply_reader.cpp) read into: the readers are generic in both, so the
// tests need no CGAL.
#ifndef MESHIMPROVE_TEST_READER_TEST_SOUP_H
#define MESHIMPROVE_TEST_READER_TEST_SOUP_H

#include <cstddef>
#include <vector>

namespace reader_test {

struct P
{
  P(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  double x, y, z;
};

struct Soup
{
  std::vector<P> points;
  std::vector<std::vector<std::size_t>> polygons;
};

} // namespace reader_test

#endif // MESHIMPROVE_TEST_READER_TEST_SOUP_H
