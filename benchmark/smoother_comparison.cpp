// Speed and memory of TD against the other smoothers a CGAL user can call
// (issue 6). Usage:
//   smoother_comparison MESH [--subdivisions S] [--passes P] [--only td]
//                       [--repeats N] [--scaling A..B] [--no-comparison] [--out DIR]
//
// Side-by-side comparison (unless --no-comparison): MESH is subdivided S times
// with Loop's scheme (default 3), then each smoother runs P passes (default 5)
// on its own copy of the mesh, in this process, N times (default 3; the jet
// and input-surface rows once), and the fastest run counts. The N runs are
// taken in rounds, one run of each smoother per round, so that the machine's
// slower stretches weigh on all smoothers alike. Prints vertex-iterations per
// second and the ratio to single-threaded TD; the set-up of a TD call (a call
// with 0 passes) with and without the jet projection; the peak resident memory.
// One more row runs two 1-thread TD calls at once, one per thread, each on its
// own copy: their vertex-iterations per second over one call's say what two
// threads give on the machine when the work needs no synchronisation (its
// memory, caches and page faults shared), a yardstick for the 2-thread row.
//
// Scaling series (--scaling A..B, e.g. 0..4): for every S in A..B, a fresh
// child process reads MESH, subdivides it S times and runs TD on 1 and on 2
// threads (each on its own copy of the mesh), at least N times and until about
// 1 s was measured, keeping the fastest. It measures the time per
// vertex-iteration, the page faults of the fastest call (minor faults of the
// whole process during it: pages the call touched that the process did not
// hold, fresh from the kernel, also where malloc had given them back after an
// earlier call), and memory (of the first call) in two ways:
//   - heap: this driver replaces operator new/delete and counts the bytes
//     live in the heap (malloc_usable_size of every block). The mesh's memory
//     is the growth of the live bytes from before reading MESH to after the
//     subdivision (what the Surface_mesh holds, capacity included); the extra
//     memory of a TD call is the peak of the live bytes during the call minus
//     the live bytes before it.
//   - resident: the resident-set growth while building the mesh (VmRSS, after
//     malloc_trim), and the high-water mark VmHWM during the call (reset with
//     /proc/self/clear_refs 5 just before it) minus VmRSS before it.
// The memory ratio of a call is (mesh + extra peak of the call) / mesh, with
// the heap numbers: the peak memory of TD in units of the mesh's own memory.
//
// Before the scaling series, between the two parts and at the end it times a
// cache line's round trip between CPU 0 and CPU 1 (cpu_round_trip_ns()), which
// the captions of the tables give: on a VM, how far apart the two CPUs are.
//
// At the end it prints the targets of issue 6 with the ratios measured in this
// run, each "met" or "not met". With --out DIR the tables are also written to
// DIR/comparison.md, DIR/scaling.md and DIR/targets.md.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/projection.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/subdivision_method_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif
#ifdef SMI_WITH_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#endif

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// ---------------------------------------------------------------------------
// Heap accounting: every operator new/delete of the program goes through here.
// Counting is switched on only in the children of the scaling series, before
// they read the mesh, so the side-by-side timings carry no counting cost.
namespace heap {
bool counting = false;
std::atomic<long long> live{0};
std::atomic<long long> peak{0};

inline void on_alloc(void* p)
{
  if(!counting || !p) return;
  const long long now = live.fetch_add(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed) +
                        static_cast<long long>(malloc_usable_size(p));
  long long seen = peak.load(std::memory_order_relaxed);
  while(now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed)) {}
}
inline void on_free(void* p)
{
  if(counting && p) live.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
}
void* allocate(std::size_t n)
{
  void* p = std::malloc(n ? n : 1);
  if(!p) throw std::bad_alloc();
  on_alloc(p);
  return p;
}
void* allocate_aligned(std::size_t n, std::size_t alignment)
{
  void* p = nullptr;
  if(posix_memalign(&p, std::max(alignment, sizeof(void*)), n ? n : 1) != 0) throw std::bad_alloc();
  on_alloc(p);
  return p;
}
void release(void* p) noexcept
{
  on_free(p);
  std::free(p);
}
void reset_peak() { peak.store(live.load()); }
} // namespace heap

void* operator new(std::size_t n) { return heap::allocate(n); }
void* operator new[](std::size_t n) { return heap::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try { return heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try { return heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a) { return heap::allocate_aligned(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return heap::allocate_aligned(n, std::size_t(a)); }
void operator delete(void* p) noexcept { heap::release(p); }
void operator delete[](void* p) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t) noexcept { heap::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }

namespace SMI = CGAL::Surface_mesh_improvement;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

constexpr double MiB = 1024.0 * 1024.0;

double seconds_of(const std::function<void()>& job)
{
  const auto start = std::chrono::steady_clock::now();
  job();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Minor page faults of this process so far (all its threads).
long minor_faults()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

double peak_resident_mib()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

// A "VmRSS:" / "VmHWM:" line of /proc/self/status, in bytes (-1 if absent).
double status_bytes(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while(std::getline(status, line))
    if(line.compare(0, n, key) == 0) return std::atof(line.c_str() + n) * 1024.0;
  return -1;
}

// Resets VmHWM to the current VmRSS (Linux >= 4.0); false if not allowed.
bool reset_resident_high_water_mark()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return bool(clear);
}

std::string load_average()
{
  std::ifstream f("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if(!(f >> a >> b >> c)) return "unknown";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", a, b, c);
  return text;
}

std::string one_minute_load()
{
  std::ifstream f("/proc/loadavg");
  double a = 0;
  if(!(f >> a)) return "unknown";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", a);
  return text;
}

std::string format(const char* fmt, double value)
{
  char text[64];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

// How long a cache line takes to go from CPU 0 to CPU 1 and back: two
// threads, pinned one to each, take turns on one atomic, 100,000 times; the
// fastest of 5 rounds, in ns. On a VM it tells how far apart the host put the
// two CPUs: from one run to the next it changed the 2-thread speed-up of the
// small sizes more than any change of the code (HISTORY.md, section "The
// join on all threads"). Negative where it cannot be measured.
double cpu_round_trip_ns()
{
#if defined(__linux__)
  if(sysconf(_SC_NPROCESSORS_ONLN) < 2) return -1;
  const auto pin = [](int cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
  };
  constexpr int turns = 100000;
  double best = -1;
  for(int round = 0; round < 5; ++round)
  {
    alignas(64) std::atomic<int> ball{0};
    std::atomic<bool> pinned_ok{true};
    std::atomic<int> ready{0};
    double seconds = 0;
    std::thread second([&] {
      if(!pin(1)) pinned_ok = false;
      ++ready;
      while(ready.load() < 2) {}
      for(int i = 0; i < turns && pinned_ok; ++i)
      {
        while(ball.load(std::memory_order_acquire) != 2 * i + 1) {}
        ball.store(2 * i + 2, std::memory_order_release);
      }
    });
    std::thread first([&] {
      if(!pin(0)) pinned_ok = false;
      ++ready;
      while(ready.load() < 2) {}
      if(!pinned_ok) return;
      const auto start = std::chrono::steady_clock::now();
      for(int i = 0; i < turns; ++i)
      {
        ball.store(2 * i + 1, std::memory_order_release);
        while(ball.load(std::memory_order_acquire) != 2 * i + 2) {}
      }
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    first.join();
    second.join();
    if(!pinned_ok) return -1;
    const double ns = seconds * 1e9 / turns;
    if(best < 0 || ns < best) best = ns;
  }
  return best;
#else
  return -1;
#endif
}

std::string round_trip_text(double ns) { return ns < 0 ? std::string("not measured") : format("%.0f ns", ns); }

std::string verdict(bool met) { return met ? "met" : "not met"; }

bool read_and_subdivide(const char* file, unsigned subdivisions, Mesh& mesh)
{
  if(!PMP::IO::read_polygon_mesh(file, mesh) || is_empty(mesh)) return false;
  if(subdivisions > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(subdivisions));
  return true;
}

// TD with its quality check, P passes, on 1 thread (Sequential_tag) or on
// `threads` TBB threads (Parallel_tag).
void run_td(Mesh& mesh, unsigned threads, unsigned passes)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(threads > 1)
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SMI::trapezium_drawing<CGAL::Parallel_tag>(mesh, CGAL::parameters::number_of_iterations(passes));
    return;
  }
#endif
  (void)threads;
  SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(passes));
}

// ---------------------------------------------------------------------------
// Scaling series: one child process per size.
struct Scaling_call
{
  double seconds = -1;        // the fastest of `runs` calls
  long faults = -1;           // minor page faults during that call
  int runs = 0;
  double extra_heap = -1;     // bytes
  double extra_resident = -1; // bytes, -1 when VmHWM cannot be reset
};

struct Scaling_row
{
  int ok = 0;
  unsigned subdivisions = 0;
  double vertices = 0, faces = 0;
  double mesh_heap = 0, mesh_resident = 0;
  Scaling_call td[2]; // 1 thread, 2 threads
  int same_result = -1; // 1 / 0, -1 when the 2-thread run is not built
  double child_peak_resident = 0;
  double load_after = -1; // 1-minute load average when the child ended
};

Scaling_call measured_td_call(const Mesh& mesh, unsigned threads, unsigned passes, unsigned repeats, Mesh& result)
{
  result = mesh;
  Scaling_call call;
  malloc_trim(0);
  const double heap_before = double(heap::live.load());
  const double resident_before = status_bytes("VmRSS:");
  const bool hwm = reset_resident_high_water_mark();
  heap::reset_peak();
  long faults = minor_faults();
  call.seconds = seconds_of([&] { run_td(result, threads, passes); });
  call.faults = minor_faults() - faults;
  call.extra_heap = double(heap::peak.load()) - heap_before;
  if(hwm) call.extra_resident = status_bytes("VmHWM:") - resident_before;
  call.runs = 1;
  // Repeat the call (on fresh copies) at least `repeats` times and until about a second
  // has been measured (small meshes take milliseconds), and keep the fastest, so that a busy moment of a shared machine
  // weighs less.
  double total = call.seconds;
  while((total < 1.0 || call.runs < int(repeats)) && call.runs < 50)
  {
    Mesh again = mesh;
    faults = minor_faults();
    const double t = seconds_of([&] { run_td(again, threads, passes); });
    faults = minor_faults() - faults;
    if(t < call.seconds)
    {
      call.seconds = t;
      call.faults = faults;
    }
    total += t;
    ++call.runs;
  }
  return call;
}

Scaling_row scaling_child(const char* file, unsigned subdivisions, unsigned passes, unsigned repeats)
{
  Scaling_row row;
  row.subdivisions = subdivisions;
  heap::counting = true;
  malloc_trim(0);
  const double heap_start = double(heap::live.load());
  const double resident_start = status_bytes("VmRSS:");
  Mesh mesh;
  if(!read_and_subdivide(file, subdivisions, mesh)) return row;
  malloc_trim(0);
  row.mesh_heap = double(heap::live.load()) - heap_start;
  row.mesh_resident = status_bytes("VmRSS:") - resident_start;
  row.vertices = double(num_vertices(mesh));
  row.faces = double(num_faces(mesh));

  Mesh one_thread, two_threads;
  row.td[0] = measured_td_call(mesh, 1, passes, repeats, one_thread);
#ifdef CGAL_LINKED_WITH_TBB
  row.td[1] = measured_td_call(mesh, 2, passes, repeats, two_threads);
  row.same_result = 1;
  for(auto v : vertices(mesh))
    if(one_thread.point(v) != two_threads.point(v)) { row.same_result = 0; break; }
#endif
  row.child_peak_resident = peak_resident_mib() * MiB;
  row.ok = 1;
  return row;
}

bool run_scaling_size(const char* file, unsigned subdivisions, unsigned passes, unsigned repeats, Scaling_row& row)
{
  int channel[2];
  if(pipe(channel) != 0) return false;
  std::cout.flush();
  const pid_t child = fork();
  if(child < 0) return false;
  if(child == 0)
  {
    close(channel[0]);
    const Scaling_row measured = scaling_child(file, subdivisions, passes, repeats);
    const ssize_t written = write(channel[1], &measured, sizeof measured);
    _exit(written == ssize_t(sizeof measured) && measured.ok ? 0 : 1);
  }
  close(channel[1]);
  std::size_t got = 0;
  char* bytes = reinterpret_cast<char*>(&row);
  while(got < sizeof row)
  {
    const ssize_t n = read(channel[0], bytes + got, sizeof row - got);
    if(n <= 0) break;
    got += std::size_t(n);
  }
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return got == sizeof row && row.ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void emit(const std::string& text, const std::string& out_dir, const char* name)
{
  std::cout << text << std::flush;
  if(out_dir.empty()) return;
  std::ofstream file(out_dir + "/" + name);
  file << text;
  if(!file) std::cerr << "smoother_comparison: cannot write " << out_dir << "/" << name << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  const char* usage =
    "usage: smoother_comparison MESH [--subdivisions S] [--passes P] [--only td]\n"
    "                           [--repeats N] [--scaling A..B] [--no-comparison] [--out DIR]\n";
  if(argc < 2 || argv[1][0] == '-')
  {
    std::cerr << usage;
    return 1;
  }
  unsigned subdivisions = 3, passes = 5, repeats = 3;
  int scaling_first = -1, scaling_last = -1;
  bool only_td = false, comparison = true;
  std::string out_dir;
  for(int i = 2; i < argc; ++i)
  {
    const bool has_value = i + 1 < argc;
    if(!std::strcmp(argv[i], "--subdivisions") && has_value) subdivisions = unsigned(std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--passes") && has_value) passes = unsigned(std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--only") && has_value) only_td = std::string(argv[++i]) == "td";
    else if(!std::strcmp(argv[i], "--repeats") && has_value) repeats = unsigned(std::max(1, std::atoi(argv[++i])));
    else if(!std::strcmp(argv[i], "--no-comparison")) comparison = false;
    else if(!std::strcmp(argv[i], "--out") && has_value) out_dir = argv[++i];
    else if(!std::strcmp(argv[i], "--scaling") && has_value)
    {
      if(std::sscanf(argv[++i], "%d..%d", &scaling_first, &scaling_last) != 2 || scaling_first < 0 ||
         scaling_last < scaling_first || scaling_last > 6)
      {
        std::cerr << "smoother_comparison: --scaling takes A..B with 0 <= A <= B <= 6\n";
        return 1;
      }
    }
    else
    {
      std::cerr << "smoother_comparison: unknown or incomplete option '" << argv[i] << "'\n" << usage;
      return 1;
    }
  }
  if(passes == 0)
  {
    std::cerr << "smoother_comparison: --passes must be at least 1\n";
    return 1;
  }
  std::cout << "load average at start: " << load_average() << " (1, 5, 15 min), " << sysconf(_SC_NPROCESSORS_ONLN)
            << " cores online\n";
  // Before, between and after the two parts of the run (before any TBB thread: the children fork).
  const double round_trip_at_start = cpu_round_trip_ns();
  std::cout << "cache line CPU 0 -> CPU 1 -> CPU 0: " << round_trip_text(round_trip_at_start) << "\n";
  double round_trip_between = round_trip_at_start, round_trip_at_end = -1;

  // --- scaling series first: the children are forked before this process starts TBB threads.
  std::vector<Scaling_row> scaling;
  if(scaling_first >= 0)
  {
    std::cout << "scaling: " << argv[1] << ", " << scaling_first << ".." << scaling_last
              << " Loop subdivisions, " << passes << " passes, one child process per size\n";
    for(int s = scaling_first; s <= scaling_last; ++s)
    {
      Scaling_row row;
      if(!run_scaling_size(argv[1], unsigned(s), passes, repeats, row))
      {
        std::cerr << "smoother_comparison: the scaling run with " << s << " subdivisions failed\n";
        return 2;
      }
      std::cout << "  " << s << " subdivisions: " << std::size_t(row.vertices) << " vertices, TD 1 thread "
                << format("%.3f", row.td[0].seconds) << " s, 2 threads " << format("%.3f", row.td[1].seconds)
                << " s, load average " << load_average() << std::endl;
      std::ifstream("/proc/loadavg") >> row.load_after;
      scaling.push_back(row);
    }
  }

  if(!scaling.empty())
  {
    round_trip_between = cpu_round_trip_ns();
    std::cout << "cache line CPU 0 -> CPU 1 -> CPU 0 after the scaling series: " << round_trip_text(round_trip_between)
              << "\n";
  }

  // --- side by side
  // `work`: the calls a run makes, each of `vertex_iterations` (2 for the row of two calls at once).
  struct Row { std::string name; double seconds; std::string load; unsigned runs; double work; };
  std::vector<Row> rows;
  double td_setup = -1, jet_setup = -1, td_jet = -1, surface_setup = -1, td_surface = -1;
  std::size_t jet_fallbacks = 0;
  double vertex_iterations = 0;
  std::size_t compared_vertices = 0;
  auto find = [&](const std::string& prefix) -> double {
    for(const Row& r : rows)
      if(r.name.compare(0, prefix.size(), prefix) == 0) return r.seconds;
    return -1;
  };
  if(comparison)
  {
    Mesh base;
    if(!read_and_subdivide(argv[1], subdivisions, base))
    {
      std::cerr << "cannot read " << argv[1] << "\n";
      return 2;
    }
    compared_vertices = num_vertices(base);
    vertex_iterations = double(num_vertices(base)) * passes;
    std::cout << "comparison: " << argv[1] << ", " << subdivisions << " Loop subdivisions, " << num_vertices(base)
              << " vertices, " << num_faces(base) << " faces; " << passes << " passes\n"
              << "memory after building the mesh: " << format("%.1f", peak_resident_mib()) << " MiB peak resident\n";

    auto report_row = [&] {
      std::cout << "  " << rows.back().name << ": " << format("%.3f", rows.back().seconds) << " s (fastest of "
                << rows.back().runs << "), "
                << format("%.2f", rows.back().work * vertex_iterations / rows.back().seconds / 1e6)
                << " M vertex-iterations/s, peak " << format("%.1f", peak_resident_mib()) << " MiB, load average "
                << load_average() << std::endl;
    };
    // Times `smoothers` in `rounds` rounds, one run of each per round, and adds
    // a row for each with its fastest run. Rounds rather than all runs of one
    // smoother in a row: a slower stretch of the machine (this VM's speed
    // drifts within minutes) then weighs on all of them alike rather than on
    // those that happened to run in it, and the ratios between them are what
    // the targets read. `once` prepares its own input (not timed) and returns
    // the seconds of one run.
    struct Timed
    {
      std::string name;
      std::function<double()> once;
      double work = 1;
    };
    auto run = [&](const std::vector<Timed>& smoothers, unsigned rounds) {
      std::vector<double> best(smoothers.size(), 1e300);
      for(unsigned r = 0; r < rounds; ++r)
        for(std::size_t i = 0; i < smoothers.size(); ++i) best[i] = std::min(best[i], smoothers[i].once());
      const std::string load = one_minute_load();
      for(std::size_t i = 0; i < smoothers.size(); ++i)
      {
        rows.push_back({smoothers[i].name, best[i], load, rounds, smoothers[i].work});
        report_row();
      }
    };
    auto on_copy = [&](std::function<void(Mesh&)> smooth) -> std::function<double()> {
      return [&base, smooth] {
        Mesh m = base;
        return seconds_of([&] { smooth(m); });
      };
    };

    // The smoothers timed `repeats` times, in rounds (see run()).
    std::vector<Timed> timed;
    SMI::Improvement_report td_report;
    timed.push_back({"TD, quality check, 1 thread", on_copy([&](Mesh& m) {
                       td_report = SMI::trapezium_drawing(m, CGAL::parameters::number_of_iterations(passes));
                     })});
#ifdef CGAL_LINKED_WITH_TBB
    timed.push_back({"TD, quality check, 2 threads", on_copy([&](Mesh& m) { run_td(m, 2, passes); })});
#endif
    // What two threads give on this machine without synchronisation: two
    // 1-thread calls at once, one per thread, on two copies, with nothing
    // shared but the memory, the caches and the kernel (page faults). Its
    // speed over TD's on 1 thread is a yardstick for the 2-thread row (not a
    // bound: a 2-thread call faults the pages of one call, not of two, and
    // its process may hold its memory otherwise).
    timed.push_back({"two TD calls at once, 1 thread each, each on its own copy", [&] {
                       Mesh a = base, b = base;
                       return seconds_of([&] {
                         std::thread other([&] { SMI::trapezium_drawing(b, CGAL::parameters::number_of_iterations(passes)); });
                         SMI::trapezium_drawing(a, CGAL::parameters::number_of_iterations(passes));
                         other.join();
                       });
                     },
                     2});
    if(!only_td)
    {
      timed.push_back({"Laplacian (this package), 1 thread", on_copy([&](Mesh& m) {
                         SMI::laplacian_smoothing(m, CGAL::parameters::number_of_iterations(passes));
                       })});
      timed.push_back({"CGAL tangential_relaxation", on_copy([&](Mesh& m) {
                         PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(passes));
                       })});
      timed.push_back({"CGAL angle_and_area_smoothing (defaults)", on_copy([&](Mesh& m) {
                         PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(passes));
                       })});
#ifdef SMI_WITH_OPENMESH
      timed.push_back({"OpenMesh JacobiLaplaceSmootherT (tangential, C0)", [&] {
                         using OM = OpenMesh::TriMesh_ArrayKernelT<>;
                         OM om;
                         std::vector<OM::VertexHandle> handles;
                         for(auto v : vertices(base))
                           handles.push_back(om.add_vertex(
                             OM::Point(float(base.point(v).x()), float(base.point(v).y()), float(base.point(v).z()))));
                         for(auto f : faces(base))
                         {
                           std::vector<OM::VertexHandle> c;
                           for(auto v : CGAL::vertices_around_face(halfedge(f, base), base)) c.push_back(handles[std::size_t(v)]);
                           om.add_face(c);
                         }
                         om.request_vertex_normals();
                         om.request_face_normals();
                         om.update_normals();
                         return seconds_of([&] {
                           OpenMesh::Smoother::JacobiLaplaceSmootherT<OM> smoother(om);
                           smoother.initialize(OpenMesh::Smoother::SmootherT<OM>::Tangential,
                                               OpenMesh::Smoother::SmootherT<OM>::C0);
                           smoother.smooth(passes);
                         });
                       }});
#endif
    }
    run(timed, repeats);
    std::cout << "    TD moves per pass (moved / refused of " << td_report.number_of_free_vertices << " free vertices):";
    for(std::size_t p = 0; p < td_report.moved_vertices_per_pass.size(); ++p)
      std::cout << " " << td_report.moved_vertices_per_pass[p] << "/" << td_report.rejected_moves_per_pass[p];
    std::cout << std::endl;
    // Set-up of a call: a call with 0 passes (working copy, reference normals, colouring, write-back).
    td_setup = 1e300;
    for(unsigned r = 0; r < repeats; ++r)
      td_setup = std::min(td_setup, on_copy([](Mesh& m) {
                            SMI::trapezium_drawing(m, CGAL::parameters::number_of_iterations(0));
                          })());
    std::cout << "  TD set-up of a call (0 passes, fastest of " << repeats << "): " << format("%.3f", td_setup) << " s"
              << std::endl;
    // Phases of one call, seen from outside through the progress callback, which the
    // engine calls with (pass + 1) / P at the end of every pass (after writing the
    // positions of that pass back into the mesh, which a call without callback does once).
    std::vector<double> phases; // start to end of pass 1, then each pass, then the rest
    {
      Mesh m = base;
      using clock = std::chrono::steady_clock;
      const auto start = clock::now();
      auto last = start;
      unsigned next_pass = 0;
      const std::function<bool(double)> at_progress = [&](double share) {
        if(next_pass < passes && share == double(next_pass + 1) / double(passes))
        {
          const auto now = clock::now();
          phases.push_back(std::chrono::duration<double>(now - last).count());
          last = now;
          ++next_pass;
        }
        return true;
      };
      SMI::trapezium_drawing(m, CGAL::parameters::number_of_iterations(passes).callback(at_progress));
      phases.push_back(std::chrono::duration<double>(clock::now() - last).count());
    }
    std::cout << "  TD phases of one call with a callback (set-up + pass 1, passes 2.., after the last pass):";
    for(double t : phases) std::cout << " " << format("%.3f", t);
    std::cout << " s" << std::endl;
#ifdef CGAL_EIGEN3_ENABLED
    // The jet fits take about a minute on the default size: once each.
    jet_setup = on_copy([](Mesh& m) {
      SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::JET).number_of_iterations(0));
    })();
    std::cout << "  TD + jet set-up of a call (0 passes, jet fits included): " << format("%.3f", jet_setup) << " s"
              << std::endl;
    {
      SMI::Improvement_report jet_report;
      run({{"TD + jet projection, 1 thread", on_copy([&](Mesh& m) {
              jet_report = SMI::trapezium_drawing(
                m, SMI::parameters::projection(SMI::Projection::JET).number_of_iterations(passes));
            })}},
          1);
      td_jet = rows.back().seconds;
      jet_fallbacks = jet_report.number_of_projection_fallbacks;
    }
#endif
    // The input-surface projection: the input's triangles frozen per call, and
    // one closest-point query per tried position (local, or in the AABB tree).
    surface_setup = on_copy([](Mesh& m) {
      SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::INPUT_SURFACE).number_of_iterations(0));
    })();
    std::cout << "  TD + input-surface set-up of a call (0 passes, AABB tree included): " << format("%.3f", surface_setup)
              << " s" << std::endl;
    run({{"TD + input-surface projection, 1 thread", on_copy([&](Mesh& m) {
            SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::INPUT_SURFACE).number_of_iterations(passes));
          })}},
        1);
    td_surface = rows.back().seconds;
    std::cout << "load average at the end of the comparison: " << load_average() << "\n";
    round_trip_at_end = cpu_round_trip_ns();
    std::cout << "cache line CPU 0 -> CPU 1 -> CPU 0 after the comparison: " << round_trip_text(round_trip_at_end)
              << "\n\n";

    std::ostringstream table;
    table << "Side by side: " << subdivisions << " Loop subdivisions, " << num_vertices(base) << " vertices, "
          << num_faces(base) << " faces, " << passes << " passes, each smoother on its own copy; seconds are the "
          << "fastest of `runs` runs, taken in rounds of one run of each smoother with several runs (the TD "
             "projections run once, after them). A cache line went from CPU 0 to CPU 1 and back (two pinned "
             "threads taking turns, see cpu_round_trip_ns()) in "
          << round_trip_text(round_trip_between) << " before the comparison and " << round_trip_text(round_trip_at_end)
          << " after it.\n\n"
          << "| smoother | seconds | runs | M vertex-iterations/s | ns per vertex-iteration | "
             "speed / TD (1 thread) speed | load average (1 min) after |\n"
          << "|---|---:|---:|---:|---:|---:|---:|\n";
    for(const Row& r : rows)
      table << "| " << r.name << " | " << format("%.3f", r.seconds) << " | " << r.runs << " | "
            << format("%.2f", r.work * vertex_iterations / r.seconds / 1e6) << " | "
            << format("%.0f", r.seconds / (r.work * vertex_iterations) * 1e9) << " | "
            << format("%.2f", r.work * rows.front().seconds / r.seconds) << " | " << r.load << " |\n";
    table << "\nSet-up of a TD call, as far as a call with 0 passes goes (the working copy and the walks around the "
             "vertices; such a call returns before the reference normals, the visit schedule and the quality cache, "
             "which the phases below count with pass 1): "
          << format("%.3f", td_setup) << " s, so the rest of a call takes about "
          << format("%.3f", (rows.front().seconds - td_setup) / passes) << " s per pass.\n";
    if(phases.size() == passes + 1)
    {
      table << "Phases of one TD call (1 thread, once, with a progress callback: the engine then writes the positions "
               "back after every pass): set-up and pass 1 "
            << format("%.3f", phases[0]) << " s";
      for(unsigned p = 1; p < passes; ++p) table << ", pass " << p + 1 << " " << format("%.3f", phases[p]) << " s";
      table << ", after the last pass " << format("%.3f", phases[passes]) << " s.\n";
    }
    if(jet_setup >= 0)
      table << "With `projection(Projection::JET)` the set-up is " << format("%.3f", jet_setup)
            << " s: the jet fits of a call take about " << format("%.3f", jet_setup - td_setup) << " s ("
            << format("%.2f", (jet_setup - td_setup) / double(num_vertices(base)) * 1e6) << " us per vertex); "
            << jet_fallbacks << " vertices fell back.\n";
    else
      table << "The jet projection row needs Eigen (CGAL::Eigen3_support): not built.\n";
    if(surface_setup >= 0)
      table << "With `projection(Projection::INPUT_SURFACE)` the set-up is " << format("%.3f", surface_setup)
            << " s (the frozen triangles of the input and the flatness test of every 2-ring: about "
            << format("%.3f", surface_setup - td_setup) << " s more); the passes then take "
            << format("%.3f", td_surface - surface_setup) << " s, against "
            << format("%.3f", find("TD, quality check, 1 thread") - td_setup)
            << " s without projection (a closest point among the input faces around the vertex for every "
            << "tried position, in the AABB tree of the whole input for the few that fall on their outline).\n";
    table << "Peak resident memory of the process after the comparison: " << format("%.1f", peak_resident_mib())
          << " MiB.\n\n";
    emit(table.str(), out_dir, "comparison.md");
  }

  if(!scaling.empty())
  {
    std::ostringstream table;
    table << "Scaling: TD with the quality check, " << passes
          << " passes, every size in a fresh child process; the time of a call is the fastest of `runs` calls "
             "(at least " << repeats << ", on fresh copies, and until about 1 s was measured); \"page faults\": the "
             "minor faults of the process during that call (pages it touched for the first time since the kernel "
             "gave them to the process). A cache line went from CPU 0 to CPU 1 and back in "
          << round_trip_text(round_trip_at_start) << " before the series and " << round_trip_text(round_trip_between)
          << " after it.\n\n"
          << "| subdivisions | vertices | faces | TD 1 thread s | runs | ns per vertex-iteration | page faults | "
             "TD 2 threads s | runs | ns per vertex-iteration | page faults | 2 threads speed-up | same result | "
             "load average (1 min) after |\n"
          << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
    for(const Scaling_row& r : scaling)
    {
      const double vi = r.vertices * passes;
      table << "| " << r.subdivisions << " | " << std::size_t(r.vertices) << " | " << std::size_t(r.faces) << " | "
            << format("%.3f", r.td[0].seconds) << " | " << r.td[0].runs << " | "
            << format("%.0f", r.td[0].seconds / vi * 1e9) << " | " << r.td[0].faults << " | ";
      if(r.same_result >= 0)
        table << format("%.3f", r.td[1].seconds) << " | " << r.td[1].runs << " | "
              << format("%.0f", r.td[1].seconds / vi * 1e9) << " | " << r.td[1].faults << " | "
              << format("%.2f", r.td[0].seconds / r.td[1].seconds) << " | " << (r.same_result ? "yes" : "**no**");
      else
        table << "n/a | n/a | n/a | n/a | n/a | no TBB";
      table << " | " << format("%.2f", r.load_after) << " |\n";
    }
    table << "\nMemory (MiB) of the same runs (the first call of each). \"mesh\": heap growth while reading and "
             "subdividing (live operator-new bytes, capacity included); \"mesh RSS\": resident-set growth for the same "
             "(VmRSS, after malloc_trim); \"extra\": peak of the live heap bytes during the TD call minus those before "
             "it; \"extra RSS\": VmHWM during the call (reset with /proc/self/clear_refs) minus VmRSS before it; "
             "ratio = (mesh + extra) / mesh, the peak memory of the call in units of the mesh's own memory.\n\n"
          << "| subdivisions | vertices | mesh | mesh RSS | 1 thread: extra | extra RSS | ratio | 2 threads: extra | "
             "extra RSS | ratio | peak RSS of the child |\n"
          << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    auto mib = [](double bytes) { return bytes >= 0 ? format("%.1f", bytes / MiB) : std::string("n/a"); };
    for(const Scaling_row& r : scaling)
    {
      table << "| " << r.subdivisions << " | " << std::size_t(r.vertices) << " | " << mib(r.mesh_heap) << " | "
            << mib(r.mesh_resident);
      for(int t = 0; t < 2; ++t)
      {
        if(t == 1 && r.same_result < 0) { table << " | n/a | n/a | n/a"; continue; }
        table << " | " << mib(r.td[t].extra_heap) << " | " << mib(r.td[t].extra_resident) << " | "
              << format("%.2f", (r.mesh_heap + r.td[t].extra_heap) / r.mesh_heap);
      }
      table << " | " << mib(r.child_peak_resident) << " |\n";
    }
    table << "\nThe child holds the mesh and two working copies (one per thread count) at its peak.\n\n";
    emit(table.str(), out_dir, "scaling.md");
  }

  // --- the targets of issue 6, from what this run measured
  std::ostringstream targets;
  targets << "Targets of issue 6, measured in this run (load average at the end: " << load_average() << "):\n\n"
          << "| target | measured | verdict |\n|---|---:|---|\n";
  const double td1 = find("TD, quality check, 1 thread"), td2 = find("TD, quality check, 2 threads");
  const double relaxation = find("CGAL tangential_relaxation"), openmesh = find("OpenMesh");
  auto ratio_line = [&](const std::string& what, double ratio, double target, bool measured) {
    if(!measured) targets << "| " << what << " | not measured | not measured |\n";
    else targets << "| " << what << " | " << format("%.2f", ratio) << "x | " << verdict(ratio >= target) << " |\n";
  };
  ratio_line("TD 1 thread speed / CGAL tangential_relaxation (at least 6x)", relaxation / td1, 6.0,
             td1 > 0 && relaxation > 0);
  ratio_line("TD 1 thread speed / OpenMesh JacobiLaplaceSmootherT (at least 1x)", openmesh / td1, 1.0,
             td1 > 0 && openmesh > 0);
  ratio_line("TD 2 threads speed / TD 1 thread, side by side (at least 1.8x)", td1 / td2, 1.8, td1 > 0 && td2 > 0);
  const double two_at_once = find("two TD calls at once");
  if(!scaling.empty())
  {
    double fastest = 1e300, slowest = 0, worst_ratio = 0, worst_speedup = 1e300;
    bool all_same = true, two_threads = true;
    for(const Scaling_row& r : scaling)
    {
      const double ns = r.td[0].seconds / (r.vertices * passes) * 1e9;
      fastest = std::min(fastest, ns);
      slowest = std::max(slowest, ns);
      for(int t = 0; t < (r.same_result >= 0 ? 2 : 1); ++t)
        worst_ratio = std::max(worst_ratio, (r.mesh_heap + r.td[t].extra_heap) / r.mesh_heap);
      if(r.same_result >= 0) worst_speedup = std::min(worst_speedup, r.td[0].seconds / r.td[1].seconds);
      else two_threads = false;
      all_same = all_same && r.same_result == 1;
    }
    const Scaling_row &first = scaling.front(), &last = scaling.back();
    const std::string range = std::to_string(std::size_t(first.vertices)) + " to " +
                              std::to_string(std::size_t(last.vertices)) + " vertices";
    ratio_line("TD 2 threads speed / TD 1 thread, smallest over the scaling sizes (at least 1.8x)", worst_speedup,
               1.8, two_threads);
    const double spread = slowest / fastest - 1.0;
    targets << "| TD 1 thread time per vertex-iteration, slowest / fastest - 1, " << range << " (at most 25%) | "
            << format("%.0f", fastest) << " to " << format("%.0f", slowest) << " ns: " << format("%.0f", spread * 100)
            << "% | " << verdict(spread <= 0.25) << " |\n"
            << "| peak memory of a TD call / memory of the Surface_mesh, largest over the sizes and thread counts "
               "(at most 2x) | "
            << format("%.2f", worst_ratio) << "x | " << verdict(worst_ratio <= 2.0) << " |\n"
            << "| same result on 1 and 2 threads, every size | " << (two_threads ? (all_same ? "yes" : "no") : "n/a")
            << " | " << (two_threads ? verdict(all_same) : std::string("not measured")) << " |\n";
  }
  else
    targets << "| time per vertex-iteration spread, memory ratio | not measured (no --scaling) | not measured |\n";
  if(compared_vertices > 0 && td_surface > 0)
    targets << "\n(TD + input-surface projection on " << compared_vertices << " vertices: "
            << format("%.2f", td_surface / td1) << "x the time of TD alone.)\n";
  if(compared_vertices > 0 && td_jet > 0)
    targets << "\n(TD + jet projection on " << compared_vertices << " vertices: " << format("%.2f", td_jet / td1)
            << "x the time of TD alone.)\n";
  if(td1 > 0 && two_at_once > 0)
    targets << "\n(Two 1-thread TD calls at once, one per thread, each on its own copy: "
            << format("%.2f", 2 * td1 / two_at_once)
            << "x the vertex-iterations per second of one call on this machine, a yardstick for the 2-thread row.)\n";
  targets << "\n";
  emit(targets.str(), out_dir, "targets.md");
  return 0;
}
