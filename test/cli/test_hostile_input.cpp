// Hostile input for meshimprove (issue 8): every kind of broken or unusual
// mesh file, run through the built tool under a time limit. Each case either
// fails with the documented exit code and one error line naming the file and
// what is wrong with it, or is handled (exit 0) as the "Hostile input" table of
// README.md says. Never a crash (exit >= 128), never a hang (timeout).

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Seconds a case may take before it counts as a hang (the largest input here
// is read in milliseconds).
constexpr int time_limit = 60;

struct Outcome
{
  int status = -1; // exit code; 124 when `timeout` stopped a hang; -1 when killed by a signal
  std::string out, err;
};

std::string slurp(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class Hostile : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = fs::path(CLI_SCRATCH_DIR) / (std::string("hostile.") + info->name());
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }
  void TearDown() override
  {
    std::error_code ec;
    fs::permissions(scratch_ / "unreadable.off", fs::perms::owner_all, ec);
  }

  fs::path put(const std::string& name, const std::string& content) const
  {
    const fs::path p = scratch_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

  // meshimprove ARGS under `timeout`, its output in files of the scratch folder.
  Outcome run(const std::string& args) const
  {
    const fs::path out = scratch_ / "stdout", err = scratch_ / "stderr";
    const std::string command = "timeout " + std::to_string(time_limit) + " " + quoted(MESHIMPROVE) + " " + args +
                                " </dev/null >" + quoted(out) + " 2>" + quoted(err);
    const int raw = std::system(command.c_str());
    Outcome r;
    if(raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  // A refused input: the exit code, one error line that names `where` (the
  // file, or the face) and holds each of `what`, nothing on stdout, no output file.
  void expect_refused(const std::string& args, int code, const std::string& where, const std::vector<std::string>& what) const
  {
    SCOPED_TRACE("meshimprove " + args);
    fs::remove(scratch_ / "out.off");
    const Outcome r = run(args);
    EXPECT_NE(r.status, 124) << "hang: stopped after " << time_limit << " s";
    EXPECT_EQ(r.status, code) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << "does not say where (" << where << "): " << r.err;
    for(const std::string& w : what) EXPECT_NE(r.err.find(w), std::string::npos) << "does not say '" << w << "': " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(scratch_ / "out.off"));
  }

  // An input the tool handles: exit 0 and an output with the input's counts,
  // every coordinate finite.
  void expect_handled(const std::string& args, std::size_t vertices, std::size_t faces) const
  {
    SCOPED_TRACE("meshimprove " + args);
    const Outcome r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream in(slurp(scratch_ / "out.off"));
    std::string keyword;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> keyword >> nv >> nf >> ne;
    EXPECT_EQ(keyword, "OFF");
    EXPECT_EQ(nv, vertices);
    EXPECT_EQ(nf, faces);
    for(std::size_t i = 0; i < 3 * nv; ++i)
    {
      std::string token;
      in >> token;
      EXPECT_TRUE(std::isfinite(std::strtod(token.c_str(), nullptr))) << "coordinate " << i << ": " << token;
    }
  }

  void expect_refused(const std::string& args, int code, const fs::path& file, const std::vector<std::string>& what) const
  {
    expect_refused(args, code, file.filename().string(), what);
  }

  std::string smooth(const fs::path& in, const std::string& options = "") const
  {
    return "smooth --quiet " + options + " " + quoted(in) + " " + quoted(scratch_ / "out.off");
  }

  fs::path scratch_;
};

// Two triangles of the unit square, a free vertex in the middle of a 3x3 grid
// is what a smoother needs: a small valid mesh to break in various ways.
std::string grid_off(double scale, const std::string& extra_vertices = "", std::size_t extra = 0)
{
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << 9 + extra << " 8 0\n";
  const double xy[9][2] = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1.3, 0.8}, {2, 1}, {0, 2}, {1, 2}, {2, 2}};
  for(const auto& p : xy) s << p[0] * scale << " " << p[1] * scale << " 0\n";
  s << extra_vertices;
  s << "3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n3 3 4 7\n3 3 7 6\n3 4 5 8\n3 4 8 7\n";
  return s.str();
}

} // namespace

TEST_F(Hostile, MissingFile)
{
  const fs::path p = scratch_ / "missing.off";
  expect_refused(smooth(p), 2, p, {"no such file"});
  expect_refused("quality " + quoted(p), 2, p, {"no such file"});
}

TEST_F(Hostile, UnreadableFile)
{
  const fs::path p = put("unreadable.off", grid_off(1));
  fs::permissions(p, fs::perms::none);
  if(::geteuid() == 0)
  {
    // Permissions do not stop root: the file is read like any other.
    expect_handled(smooth(p), 9, 8);
  }
  else
    expect_refused(smooth(p), 2, p, {"cannot open"});
  const fs::path dir = scratch_ / "folder.off";
  fs::create_directories(dir);
  expect_refused(smooth(dir), 2, dir, {"directory"});
  // A FIFO nobody writes to: opening it would block for ever.
  const fs::path fifo = scratch_ / "fifo.off";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(smooth(fifo), 2, fifo, {"not a regular file"});
}

TEST_F(Hostile, EmptyFile)
{
  for(const char* name : {"empty.off", "empty.obj", "empty.ply", "empty.stl"})
  {
    const fs::path p = put(name, "");
    expect_refused("quality " + quoted(p), 2, p, {"empty"});
  }
  const fs::path blank = put("blank.off", "\n \n\t\n");
  expect_refused("quality " + quoted(blank), 2, blank, {});
}

TEST_F(Hostile, Garbage)
{
  std::string bytes;
  std::uint32_t x = 12345;
  for(int i = 0; i < 4096; ++i)
  {
    x = x * 1103515245u + 12345u;
    bytes += char(x >> 24);
  }
  for(const char* name : {"garbage.off", "garbage.obj", "garbage.ply", "garbage.stl"})
  {
    const fs::path p = put(name, bytes);
    SCOPED_TRACE(name);
    const Outcome r = run("quality " + quoted(p));
    // Refused; which reason CGAL's reader of each format finds first is not specified.
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
  const fs::path text = put("words.off", "this is not a mesh\n");
  expect_refused("quality " + quoted(text), 2, text, {"not an OFF file"});
}

TEST_F(Hostile, TruncatedFile)
{
  const std::string whole = grid_off(1);
  const fs::path in_vertices = put("cut_vertices.off", whole.substr(0, whole.find("1.3")));
  expect_refused(smooth(in_vertices), 2, in_vertices, {"announces 9 vertices"});
  const fs::path in_faces = put("cut_faces.off", whole.substr(0, whole.find("3 3 4 7")));
  expect_refused(smooth(in_faces), 2, in_faces, {"announces 8 faces", "has 4"});
  // Counts that no file of this size can hold: refused before anything is allocated.
  const fs::path huge = put("huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n");
  expect_refused(smooth(huge), 2, huge, {"2000000000 vertices"});
  // A keyword closed by a byte CGAL's parser swallows (fuzzer find: CGAL's
  // reader then allocated 111 million faces), written out in the message.
  const fs::path header_only = put("header_only.off", std::string("OFF\xEC" "3 111111111\n11"));
  expect_refused(smooth(header_only), 2, header_only, {"not an OFF file", "'OFF\\xEC3'"});
  const fs::path header_only2 = put("header_only2.off", "OFF 3 111111111 11");
  expect_refused(smooth(header_only2), 2, header_only2, {"announces 3 vertices", "has 0"});
  const fs::path huge_face = put("huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000000 0 1 2\n");
  expect_refused(smooth(huge_face), 2, huge_face, {"polygon 0", "vertex count"});
  const fs::path huge_index = put("huge_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1e300\n");
  expect_refused(smooth(huge_index), 2, huge_index, {"polygon 0", "1e300"});
  const fs::path obj = put("cut.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 ");
  expect_refused(smooth(obj), 2, obj, {});
}

TEST_F(Hostile, NotFiniteCoordinates)
{
  for(const char* bad : {"nan", "inf", "-inf", "1e999"})
  {
    std::string text = grid_off(1);
    text.replace(text.find("1.3"), 3, bad);
    const fs::path p = put(std::string("bad_") + (bad[0] == '-' ? "minus" : bad) + ".off", text);
    expect_refused(smooth(p), 2, p, {"vertex 4", "not a finite number"});
  }
  const fs::path obj = put("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_refused(smooth(obj), 2, obj, {"vertex 1", "not a finite number"});
}

TEST_F(Hostile, IsolatedVerticesAreKeptAndStay)
{
  const fs::path p = put("isolated.off", grid_off(1, "5 5 5\n-7 0.5 1e3\n", 2));
  expect_handled(smooth(p), 11, 8);
  const std::string out = slurp(scratch_ / "out.off");
  EXPECT_NE(out.find("\n5 5 5\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\n-7 0.5 1000\n"), std::string::npos) << out;
}

TEST_F(Hostile, NonManifoldEdgesAndVertices)
{
  // A third triangle on edge 0-1.
  const fs::path edge = put("edge.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  expect_refused(smooth(edge), 2, edge, {"not a valid polygon mesh"});
  // Two fans of triangles sharing only vertex 0.
  const fs::path vertex = put("vertex.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n");
  expect_refused(smooth(vertex), 2, vertex, {"not a valid polygon mesh"});
  const fs::path twice = put("twice.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n");
  expect_refused(smooth(twice), 2, twice, {"polygon 0", "twice"});
}

TEST_F(Hostile, ZeroAreaFacesAreHandled)
{
  // Vertex 4 on the segment 1-3 flattens two triangles; and a collapsed copy
  // of the grid where all of them have zero area.
  std::string flat = grid_off(1);
  flat.replace(flat.find("1.3 0.8"), 7, "0.5 0.5");
  expect_handled(smooth(put("flat.off", flat)), 9, 8);
  std::string line = "OFF\n9 8 0\n";
  for(int i = 0; i < 9; ++i) line += std::to_string(i) + " 0 0\n";
  line += grid_off(1).substr(grid_off(1).find("3 0 1 4"));
  expect_handled(smooth(put("line.off", line)), 9, 8);
}

TEST_F(Hostile, FacesOfADegreeTheMethodDoesNotTake)
{
  const fs::path pentagons =
    put("pentagons.off", "OFF\n7 2 0\n0 0 0\n1 0 0\n1.5 1 0\n0.5 1.6 0\n-0.5 1 0\n2.5 0.2 0\n2.6 1.4 0\n5 0 1 2 3 4\n4 1 5 6 2\n");
  // All their vertices are on the border: nothing moves, nothing is checked.
  expect_handled(smooth(pentagons), 7, 2);
  // Free vertex 0 in a fan of a pentagon and three triangles. TD has the
  // quality check, defined on triangles and quads: a processing error (exit 3)
  // whose message names the face, not the file.
  const fs::path fan = put("fan.off", "OFF\n7 4 0\n0 0 0\n1 0 0\n0.5 0.9 0\n-0.5 0.9 0\n-1 0 0\n-0.5 -0.9 0\n0.5 -0.9 0\n"
                                      "5 0 1 2 3 4\n3 0 4 5\n3 0 5 6\n3 0 6 1\n");
  expect_refused(smooth(fan), 3, std::string("face 0"), {"5 sides"});
  // Angle-based methods take triangles only.
  const fs::path quads = put("quads.off", "OFF\n9 4 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n"
                                          "4 0 1 4 3\n4 1 2 5 4\n4 3 4 7 6\n4 4 5 8 7\n");
  expect_refused(smooth(quads, "--method angle-based"), 3, std::string("face"), {"triangle"});
  // Plain Laplacian has no check and takes any polygon.
  expect_handled(smooth(fan, "--method laplacian"), 7, 4);
}

TEST_F(Hostile, InconsistentOrientation)
{
  std::string text = grid_off(1);
  text.replace(text.find("3 0 4 3"), 7, "3 0 3 4");
  const fs::path p = put("flipped.off", text);
  expect_refused(smooth(p), 2, p, {"not a valid polygon mesh"});
}

TEST_F(Hostile, TinyAndHugeCoordinates)
{
  for(double scale : {1e-9, 1e9})
  {
    const fs::path p = put("scaled.off", grid_off(scale));
    expect_handled(smooth(p, "--iterations 3"), 9, 8);
    // The free vertex moved, by a distance of the order of the mesh size.
    std::istringstream in(slurp(scratch_ / "out.off"));
    std::string skip;
    in >> skip >> skip >> skip >> skip;
    double x[9][3];
    for(auto& v : x) in >> v[0] >> v[1] >> v[2];
    const double moved = std::hypot(x[4][0] - 1.3 * scale, x[4][1] - 0.8 * scale);
    EXPECT_GT(moved, 1e-3 * scale);
    EXPECT_LT(moved, scale);
  }
}
