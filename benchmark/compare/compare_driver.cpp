// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

// Driver of scripts/compare.sh: times a default trapezium_drawing() call of
// two revisions of the headers (sides A and B, see compare_side.cpp) in one
// process, call after call, in rounds of one call of each side (which side
// goes first alternates), each on a fresh copy of the same mesh, after one
// unmeasured call of each. On a VM
// whose speed drifts from one second to the next, a change of a few percent
// is lost between processes run one after the other; within a round both
// sides see about the same machine, so the median of the per-round ratios
// B / A shows it. It also tells whether both sides give the same positions,
// to the bit.
//
//   compare_driver mesh.off subdivisions threads calls passes
#include "compare_mesh.h"

#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

// FNV-1a over the bytes of every coordinate, in vertex order.
std::uint64_t positions_hash(const Compare_mesh& mesh)
{
  std::uint64_t hash = 1469598103934665603ull;
  for(auto v : vertices(mesh))
  {
    const double c[3] = {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()};
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(c);
    for(std::size_t i = 0; i < sizeof(c); ++i)
    {
      hash ^= bytes[i];
      hash *= 1099511628211ull;
    }
  }
  return hash;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 6)
  {
    std::cerr << "usage: compare_driver mesh.off subdivisions threads calls passes\n";
    return 2;
  }
  Compare_mesh base;
  std::ifstream in(argv[1]);
  if(!(in >> base) || is_empty(base))
  {
    std::cerr << "compare_driver: cannot read a surface mesh from " << argv[1] << "\n";
    return 1;
  }
  const unsigned subdivisions = unsigned(std::atoi(argv[2])), threads = unsigned(std::atoi(argv[3]));
  const unsigned calls = unsigned(std::atoi(argv[4])), passes = unsigned(std::atoi(argv[5]));
  if(calls == 0 || threads == 0)
  {
    std::cerr << "compare_driver: calls and threads must be at least 1\n";
    return 2;
  }
  CGAL::Subdivision_method_3::Loop_subdivision(base, CGAL::parameters::number_of_iterations(int(subdivisions)));

  // One call of each side first, unmeasured: the first calls of a process
  // also pay for its first page faults.
  for(unsigned k = 0; k < 2; ++k)
  {
    Compare_mesh mesh = base;
    if(k)
      run_side_b(mesh, passes, threads);
    else
      run_side_a(mesh, passes, threads);
  }
  std::vector<double> time_a, time_b, ratio;
  std::uint64_t hash_a = 0, hash_b = 0;
  unsigned b_faster = 0;
  for(unsigned round = 0; round < calls; ++round)
  {
    double t[2] = {0, 0};
    for(unsigned k = 0; k < 2; ++k)
    {
      const bool side_b = (k == 0) == (round % 2 == 1);
      Compare_mesh mesh = base;
      const auto start = std::chrono::steady_clock::now();
      if(side_b)
        run_side_b(mesh, passes, threads);
      else
        run_side_a(mesh, passes, threads);
      t[side_b] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      (side_b ? hash_b : hash_a) = positions_hash(mesh);
    }
    time_a.push_back(t[0]);
    time_b.push_back(t[1]);
    ratio.push_back(t[1] / t[0]);
    b_faster += t[1] < t[0];
  }
  std::printf("%zu vertices, %u passes, %u thread(s), %u rounds\n", num_vertices(base), passes, threads, calls);
  std::printf("A: fastest %.4f s, median %.4f s\n", *std::min_element(time_a.begin(), time_a.end()), median(time_a));
  std::printf("B: fastest %.4f s, median %.4f s\n", *std::min_element(time_b.begin(), time_b.end()), median(time_b));
  std::printf("B / A: median of the rounds %.3f, of the fastest %.3f; B faster in %u of %u rounds\n", median(ratio),
              *std::min_element(time_b.begin(), time_b.end()) / *std::min_element(time_a.begin(), time_a.end()),
              b_faster, calls);
  std::printf("positions: %s (hash A %016llx, B %016llx)\n", hash_a == hash_b ? "the same to the bit" : "DIFFERENT",
              (unsigned long long)hash_a, (unsigned long long)hash_b);
  return 0;
}
