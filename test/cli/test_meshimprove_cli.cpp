// Tests of the meshimprove command-line tool. Each test runs the built binary
// through the shell, in its own scratch directory, and reads back the files
// it writes with the small parsers below (no CGAL, so this builds fast and
// does not share the tool's own reading code).

#include <gtest/gtest.h>

#ifdef __unix__
#include <sys/stat.h>
#endif

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------- running the tool

struct Result
{
  int exit_code = -1; // -1 when the shell did not exit normally
  std::string out, err;

  std::vector<std::string> err_lines() const
  {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for(std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

std::string read_file(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& content)
{
  std::ofstream out(p, std::ios::binary);
  out << content;
}

// Single quotes for the shell; the scratch paths never contain one.
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A fresh directory per test, named after it, so tests can run in parallel.
class Cli : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(CLI_SCRATCH_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  fs::path file(const std::string& name) const { return dir_ / name; }

  // Runs "meshimprove ARGS" with stdout and stderr captured in files.
  Result meshimprove(const std::string& args) const
  {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = q(MESHIMPROVE) + " " + args + " >" + q(out) + " 2>" + q(err);
    const int status = std::system(command.c_str());
    Result r;
    if(status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = read_file(out);
    r.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Runs a command that must succeed, and returns its stdout.
  std::string ok(const std::string& args) const
  {
    const Result r = meshimprove(args);
    EXPECT_EQ(r.exit_code, 0) << "meshimprove " << args << "\nstderr: " << r.err;
    EXPECT_EQ(r.err, "") << "meshimprove " << args;
    return r.out;
  }

  // Temporary files of interrupted or failed writes must never stay behind.
  void expect_no_leftover_temporaries() const
  {
    for(const auto& entry : fs::directory_iterator(dir_))
      EXPECT_EQ(entry.path().filename().string().find(".meshimprove-"), std::string::npos) << entry.path();
  }

  fs::path dir_;
};

// ---------------------------------------------------------------- reading meshes back

std::vector<std::string> tokens_of(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> t;
  for(std::string s; in >> s;) t.push_back(s);
  return t;
}

// Lines with content, comments removed.
std::vector<std::string> content_lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for(std::string line; std::getline(in, line);)
  {
    const auto hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    if(!tokens_of(line).empty()) lines.push_back(line);
  }
  return lines;
}

struct Soup
{
  std::vector<std::array<std::string, 3>> coordinates; // as written, to check the digits
  std::vector<std::vector<long>> faces;                // 0-based vertex indices

  double coordinate(std::size_t v, int c) const { return std::strtod(coordinates[v][c].c_str(), nullptr); }
};

Soup parse_off(const std::string& text)
{
  const std::vector<std::string> lines = content_lines(text);
  Soup s;
  EXPECT_GE(lines.size(), 2u);
  if(lines.size() < 2) return s;
  EXPECT_EQ(tokens_of(lines[0])[0], "OFF");
  const std::vector<std::string> counts = tokens_of(lines[1]);
  const std::size_t nv = std::stoul(counts[0]), nf = std::stoul(counts[1]);
  EXPECT_EQ(lines.size(), 2 + nv + nf);
  if(lines.size() != 2 + nv + nf) return s;
  for(std::size_t i = 0; i < nv; ++i)
  {
    const auto t = tokens_of(lines[2 + i]);
    s.coordinates.push_back({t.at(0), t.at(1), t.at(2)});
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto t = tokens_of(lines[2 + nv + f]);
    std::vector<long> face;
    for(std::size_t k = 1; k < t.size(); ++k) face.push_back(std::stol(t[k]));
    EXPECT_EQ(face.size(), std::stoul(t[0]));
    s.faces.push_back(face);
  }
  return s;
}

Soup parse_obj(const std::string& text)
{
  Soup s;
  for(const std::string& line : content_lines(text))
  {
    const auto t = tokens_of(line);
    if(t[0] == "v") s.coordinates.push_back({t.at(1), t.at(2), t.at(3)});
    if(t[0] == "f")
    {
      std::vector<long> face;
      for(std::size_t k = 1; k < t.size(); ++k) face.push_back(std::stol(t[k]) - 1); // "7" or "7/1/2"
      s.faces.push_back(face);
    }
  }
  return s;
}

// ASCII PLY with x, y, z first, then the face list, as the tool writes it.
Soup parse_ply(const std::string& text)
{
  Soup s;
  std::istringstream in(text);
  std::string line;
  std::size_t nv = 0, nf = 0;
  bool ascii = false;
  while(std::getline(in, line) && line.rfind("end_header", 0) != 0)
  {
    const auto t = tokens_of(line);
    if(t.size() >= 3 && t[0] == "element" && t[1] == "vertex") nv = std::stoul(t[2]);
    if(t.size() >= 3 && t[0] == "element" && t[1] == "face") nf = std::stoul(t[2]);
    if(t.size() >= 2 && t[0] == "format") ascii = t[1] == "ascii";
  }
  EXPECT_TRUE(ascii);
  for(std::size_t i = 0; i < nv && std::getline(in, line); ++i)
  {
    const auto t = tokens_of(line);
    s.coordinates.push_back({t.at(0), t.at(1), t.at(2)});
  }
  for(std::size_t f = 0; f < nf && std::getline(in, line); ++f)
  {
    const auto t = tokens_of(line);
    std::vector<long> face;
    for(std::size_t k = 1; k < t.size(); ++k) face.push_back(std::stol(t[k]));
    s.faces.push_back(face);
  }
  EXPECT_EQ(s.coordinates.size(), nv);
  EXPECT_EQ(s.faces.size(), nf);
  return s;
}

// ASCII STL: a triangle soup; vertices merged by identical coordinates.
struct Stl
{
  std::size_t facets = 0;
  std::set<std::tuple<double, double, double>> distinct_vertices;
};

Stl parse_stl(const std::string& text)
{
  Stl s;
  std::size_t corners = 0;
  for(const std::string& line : content_lines(text))
  {
    const auto t = tokens_of(line);
    if(t[0] == "facet") ++s.facets;
    if(t[0] == "vertex")
    {
      s.distinct_vertices.insert({std::stod(t.at(1)), std::stod(t.at(2)), std::stod(t.at(3))});
      ++corners;
    }
  }
  EXPECT_EQ(corners, 3 * s.facets);
  return s;
}

// ---------------------------------------------------------------- quality --json

struct Quality
{
  double faces = -1, min_quality = 0, mean_quality = 0, inverted_faces = -1;
  std::map<std::string, double> histogram;
};

// The number after "key": in `json`; NaN when the key is missing.
double json_number(const std::string& json, const std::string& key, std::size_t from = 0)
{
  const std::string pattern = "\"" + key + "\":";
  const auto at = json.find(pattern, from);
  if(at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + pattern.size(), nullptr);
}

const std::vector<std::string> bin_keys = {"k<0", "0-0.2", "0.2-0.4", "0.4-0.6", "0.6-0.8", "0.8-1"};

Quality parse_quality_json(const std::string& json)
{
  Quality qu;
  for(const char* key : {"faces", "min_quality", "mean_quality", "inverted_faces", "histogram"})
    EXPECT_NE(json.find("\"" + std::string(key) + "\":"), std::string::npos) << "missing key " << key << " in " << json;
  qu.faces = json_number(json, "faces");
  qu.min_quality = json_number(json, "min_quality");
  qu.mean_quality = json_number(json, "mean_quality");
  qu.inverted_faces = json_number(json, "inverted_faces");
  const auto histogram = json.find("\"histogram\":");
  for(const std::string& key : bin_keys)
  {
    qu.histogram[key] = json_number(json, key, histogram);
    EXPECT_FALSE(std::isnan(qu.histogram[key])) << "missing histogram key " << key << " in " << json;
  }
  return qu;
}

// The object `{...}` after "key": in `json` (braces matched), empty when the
// key is missing or its value is not an object.
std::string json_object(const std::string& json, const std::string& key)
{
  const std::string pattern = "\"" + key + "\":";
  auto at = json.find(pattern);
  if(at == std::string::npos) return std::string();
  at = json.find_first_not_of(' ', at + pattern.size());
  if(at == std::string::npos || json[at] != '{') return std::string();
  int depth = 0;
  for(std::size_t i = at; i < json.size(); ++i)
  {
    if(json[i] == '{') ++depth;
    if(json[i] == '}' && --depth == 0) return json.substr(at, i - at + 1);
  }
  return std::string();
}

// The keys of the outermost object of `json`, in order.
std::vector<std::string> top_level_keys(const std::string& json)
{
  std::vector<std::string> keys;
  int depth = 0;
  bool in_string = false;
  std::string current;
  for(std::size_t i = 0; i < json.size(); ++i)
  {
    const char c = json[i];
    if(in_string)
    {
      if(c == '"')
      {
        in_string = false;
        if(depth == 1 && json.compare(i + 1, 1, ":") == 0) keys.push_back(current);
      }
      else
        current += c;
      continue;
    }
    if(c == '"')
    {
      in_string = true;
      current.clear();
    }
    else if(c == '{')
      ++depth;
    else if(c == '}')
      --depth;
  }
  return keys;
}

// The quantities of `compare --json` that are {"max", "mean"} objects.
const std::vector<std::string> change_keys = {"normal_change_deg",     "dihedral_change_deg", "gaussian_curvature_change",
                                              "mean_curvature_change", "deviation",           "relative_deviation",
                                              "input_deviation",       "relative_input_deviation"};
const std::vector<std::string> compare_keys = {
  "volume_change_percent", "normal_change_deg",  "dihedral_change_deg", "gaussian_curvature_change",
  "mean_curvature_change", "deviation",          "relative_deviation",  "input_deviation",
  "relative_input_deviation", "quality_original", "quality_result"};

struct Change
{
  double max = std::nan(""), mean = std::nan("");
};

struct Comparison
{
  double volume_change_percent = std::nan("");
  std::map<std::string, Change> change;
  std::string quality_original, quality_result; // the JSON objects
};

Comparison parse_compare_json(const std::string& json)
{
  Comparison c;
  EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), 1) << "one line: " << json;
  EXPECT_EQ(top_level_keys(json), compare_keys) << json;
  c.volume_change_percent = json_number(json, "volume_change_percent");
  for(const std::string& key : change_keys)
  {
    const std::string object = json_object(json, key);
    EXPECT_NE(object, "") << "missing object " << key << " in " << json;
    EXPECT_EQ(top_level_keys(object), (std::vector<std::string>{"max", "mean"})) << key << ": " << object;
    c.change[key] = {json_number(object, "max"), json_number(object, "mean")};
  }
  c.quality_original = json_object(json, "quality_original");
  c.quality_result = json_object(json, "quality_result");
  return c;
}

// ---------------------------------------------------------------- test meshes

// A small mesh written by the test itself: a 5 x 5 vertex grid of the plane
// z = 0.25 x y (not flat, not a plane mesh), interior vertices jittered, the
// bottom row of cells as quads, the others split into two triangles, and one
// isolated vertex last: everything the output must keep as it is.
std::string mixed_mesh_off()
{
  std::uint64_t state = 12345;
  auto random = [&state] { // [-1, 1), a plain LCG is enough here
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  };
  std::ostringstream off;
  off.precision(17);
  const int n = 4;
  std::vector<std::string> faces;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if(j == 0)
        faces.push_back("4 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d));
      else
      {
        faces.push_back("3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c));
        faces.push_back("3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d));
      }
    }
  off << "OFF\n# written by cli_tests\n" << (n + 1) * (n + 1) + 1 << " " << faces.size() << " 0\n";
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      double x = i, y = j;
      if(i > 0 && i < n && j > 0 && j < n)
      {
        x += 0.3 * random();
        y += 0.3 * random();
      }
      off << x << " " << y << " " << 0.25 * x * y << "\n";
    }
  off << "7 7 7\n"; // isolated
  for(const std::string& f : faces) off << f << "\n";
  return off.str();
}

// %.17g of the value a token parses to: equal to the token when the writer
// printed the double with 17 significant digits (the shortest form that
// always reads back to the same double).
std::string reprinted(const std::string& token)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", std::strtod(token.c_str(), nullptr));
  return buffer;
}

void expect_same_faces(const Soup& a, const Soup& b)
{
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for(std::size_t f = 0; f < a.faces.size(); ++f) EXPECT_EQ(a.faces[f], b.faces[f]) << "face " << f;
}

void expect_same_coordinates(const Soup& a, const Soup& b)
{
  ASSERT_EQ(a.coordinates.size(), b.coordinates.size());
  for(std::size_t v = 0; v < a.coordinates.size(); ++v)
    for(int c = 0; c < 3; ++c) EXPECT_EQ(a.coordinate(v, c), b.coordinate(v, c)) << "vertex " << v;
}

// ================================================================ tests

TEST_F(Cli, HelpExitsZeroAndDocumentsExitCodes)
{
  const std::string help = ok("--help");
  for(const char* word : {"smooth", "quality", "compare", "generate", "--threads", "Exit codes", "4  cannot write"})
    EXPECT_NE(help.find(word), std::string::npos) << word;
  for(const char* command : {"smooth", "quality", "compare", "generate"})
  {
    const std::string h = ok(std::string(command) + " --help");
    EXPECT_NE(h.find("Usage: meshimprove " + std::string(command)), std::string::npos);
    EXPECT_NE(h.find("Example"), std::string::npos) << command;
    EXPECT_NE(h.find("Exit codes"), std::string::npos) << command;
  }
  const std::string smooth_help = ok("smooth -h");
  for(const char* word : {"td", "laplacian", "smart-laplacian", "angle-based", "weighted-angle-based", "bds", "plane",
                          "quality check", "triangle meshes only", "--iterations", "--threads", "--in-place", "--quiet"})
    EXPECT_NE(smooth_help.find(word), std::string::npos) << word;
  // Every move control: described in the options, and used in an example.
  const std::string examples = smooth_help.substr(smooth_help.find("Examples:"));
  for(const char* option : {"--acceptance", "--step-halvings", "--max-deviation", "--max-normal-change", "--min-gain",
                            "--slide-border", "--sharp-angle", "--max-crease-change"})
  {
    EXPECT_NE(smooth_help.find("\n  " + std::string(option) + " "), std::string::npos) << option;
    EXPECT_NE(examples.find(std::string(option) + " "), std::string::npos) << option;
    EXPECT_NE(help.find(option), std::string::npos) << option << " in the main help";
  }
  for(const char* word : {"strict", "relaxed", "bounding-box", "diagonal", "degrees", "detect_sharp_edges",
                          "reference normals of IN"})
    EXPECT_NE(smooth_help.find(word), std::string::npos) << word;
  EXPECT_EQ(ok("help compare"), ok("compare --help"));
}

// Every method of the table, one line of help each, saying whether it checks the quality.
TEST_F(Cli, SmoothHelpDescribesEveryMethod)
{
  const std::string help = ok("smooth --help");
  for(const char* method : {"td", "laplacian", "smart-laplacian", "angle-based", "weighted-angle-based", "bds"})
  {
    const auto at = help.find("\n  " + std::string(method) + " ");
    ASSERT_NE(at, std::string::npos) << method;
    // The description, up to the next method or the end of the table (its
    // continuation lines are indented further), on one line.
    std::size_t end = at + 1;
    while((end = help.find('\n', end)) != std::string::npos && help.compare(end, 5, "\n    ") == 0) ++end;
    std::string entry;
    for(const std::string& word : tokens_of(help.substr(at, end - at))) entry += (entry.empty() ? "" : " ") + word;
    EXPECT_TRUE(entry.find("with the quality check") != std::string::npos ||
                entry.find("no quality check") != std::string::npos)
      << entry;
  }
}

TEST_F(Cli, CompareHelpDocumentsTheJsonKeys)
{
  const std::string help = ok("compare --help");
  for(const std::string& key : compare_keys) EXPECT_NE(help.find("\"" + key + "\""), std::string::npos) << key;
  for(const char* word : {"\"max\"", "\"mean\"", "distance of each vertex of RESULT", "surface of ORIGINAL",
                          "bounding box of ORIGINAL", "quality --json", "Isolated vertices"})
    EXPECT_NE(help.find(word), std::string::npos) << word;
}

TEST_F(Cli, SmoothKeepsVerticesFacesAndTheirOrder)
{
  write_file(file("in.off"), mixed_mesh_off());
  const Soup in = parse_off(read_file(file("in.off")));
  for(const char* method : {"td", "laplacian", "smart-laplacian", "bds"}) // the methods that take quads
  {
    const std::string out = std::string(method) + ".off";
    const std::string summary = ok("smooth --method " + std::string(method) + " --iterations 3 " + q(file("in.off")) +
                                   " " + q(file(out)));
    EXPECT_NE(summary.find("moved"), std::string::npos) << summary;
    EXPECT_NE(summary.find("min"), std::string::npos) << summary;
    const Soup result = parse_off(read_file(file(out)));
    ASSERT_EQ(result.coordinates.size(), in.coordinates.size()) << method;
    expect_same_faces(in, result); // quads stay quads, same order, same numbering
    // Something moved, the isolated vertex and the border did not.
    bool moved = false;
    for(std::size_t v = 0; v < in.coordinates.size(); ++v)
    {
      const bool border = v % 5 == 0 || v % 5 == 4 || v < 5 || (v >= 20 && v < 25) || v == 25;
      for(int c = 0; c < 3; ++c)
      {
        if(border)
        {
          EXPECT_EQ(result.coordinate(v, c), in.coordinate(v, c)) << method << " vertex " << v;
        }
        moved = moved || result.coordinate(v, c) != in.coordinate(v, c);
      }
    }
    EXPECT_TRUE(moved) << method;
  }
  expect_no_leftover_temporaries();
}

TEST_F(Cli, AngleBasedMethodsSmoothTriangleMeshes)
{
  ok("generate cubic --size 8 " + q(file("grid.off")));
  const Soup in = parse_off(read_file(file("grid.off")));
  for(const char* method : {"angle-based", "weighted-angle-based"})
  {
    const std::string out = std::string(method) + ".off";
    const std::string summary =
      ok("smooth --method " + std::string(method) + " --iterations 2 " + q(file("grid.off")) + " " + q(file(out)));
    EXPECT_NE(summary.find("method " + std::string(method)), std::string::npos) << summary;
    const Soup result = parse_off(read_file(file(out)));
    ASSERT_EQ(result.coordinates.size(), in.coordinates.size()) << method;
    expect_same_faces(in, result);
    bool moved = false;
    for(std::size_t v = 0; v < in.coordinates.size(); ++v)
      for(int c = 0; c < 3; ++c) moved = moved || result.coordinate(v, c) != in.coordinate(v, c);
    EXPECT_TRUE(moved) << method;
  }
}

// The library promises the same result for every number of threads. The grid
// (16,641 vertices) is large enough for the rounds of its visit schedule to
// hold several tiles of 2048 vertices each, split between threads.
TEST_F(Cli, ThreadCountDoesNotChangeTheResult)
{
  ok("generate cubic --size 128 " + q(file("grid.off")));
  for(const char* method : {"td", "bds"})
  {
    const std::string m = method;
    for(const char* threads : {"1", "2"})
      ok("smooth --quiet --iterations 2 --method " + m + " --threads " + threads + " " + q(file("grid.off")) + " " +
         q(file(m + "-" + threads + ".off")));
    const std::string one = read_file(file(m + "-1.off")), two = read_file(file(m + "-2.off"));
    EXPECT_FALSE(one.empty()) << method;
    EXPECT_TRUE(one == two) << method << ": --threads 1 and --threads 2 give different files";
    EXPECT_NE(one, read_file(file("grid.off"))) << method << ": nothing moved, the check proves nothing";
  }
  // The default (all cores) is the same again.
  ok("smooth --quiet --iterations 2 " + q(file("grid.off")) + " " + q(file("td-default.off")));
  EXPECT_TRUE(read_file(file("td-default.off")) == read_file(file("td-1.off")));
  // With the move controls too.
  const std::string controls = " --acceptance relaxed --step-halvings 2 --max-deviation 1e-4 --sharp-angle 45 --slide-border ";
  for(const char* threads : {"1", "2"})
    ok("smooth --quiet --iterations 2 --threads " + std::string(threads) + controls + q(file("grid.off")) + " " +
       q(file("controls-" + std::string(threads) + ".off")));
  EXPECT_TRUE(read_file(file("controls-1.off")) == read_file(file("controls-2.off")));
  EXPECT_NE(read_file(file("controls-1.off")), read_file(file("td-1.off")));
  EXPECT_NE(ok("smooth --threads=1 " + q(file("grid.off")) + " " + q(file("x.off"))).find(", 1 thread,"),
            std::string::npos);
}

TEST_F(Cli, QuietPrintsNothing)
{
  write_file(file("in.off"), mixed_mesh_off());
  EXPECT_EQ(ok("smooth --quiet " + q(file("in.off")) + " " + q(file("out.off"))), "");
  EXPECT_TRUE(fs::exists(file("out.off")));
}

TEST_F(Cli, CoordinatesKeepFullDoublePrecision)
{
  ok("generate cubic --size 8 " + q(file("grid.off")));
  ok("smooth --iterations 2 " + q(file("grid.off")) + " " + q(file("smooth.off")));
  for(const char* name : {"grid.off", "smooth.off"})
  {
    const Soup s = parse_off(read_file(file(name)));
    std::size_t long_tokens = 0;
    for(const auto& p : s.coordinates)
      for(const std::string& token : p)
      {
        EXPECT_EQ(token, reprinted(token)) << name;
        long_tokens += token.find_first_of("123456789") != std::string::npos && token.size() >= 17;
      }
    EXPECT_GT(long_tokens, 0u) << name << ": no coordinate needed 17 digits, the check proves nothing";
  }
  // Zero passes: the file comes back with exactly the same doubles.
  ok("smooth --iterations 0 " + q(file("smooth.off")) + " " + q(file("again.off")));
  expect_same_coordinates(parse_off(read_file(file("smooth.off"))), parse_off(read_file(file("again.off"))));
  EXPECT_EQ(read_file(file("smooth.off")), read_file(file("again.off")));
}

TEST_F(Cli, ObjRoundTrip)
{
  ok("generate cubic --size 8 " + q(file("grid.off")));
  const Soup off = parse_off(read_file(file("grid.off")));
  ok("smooth --iterations 0 " + q(file("grid.off")) + " " + q(file("grid.obj")));
  const Soup obj = parse_obj(read_file(file("grid.obj")));
  expect_same_coordinates(off, obj);
  expect_same_faces(off, obj);
  ok("smooth --iterations 2 " + q(file("grid.obj")) + " " + q(file("smooth.OBJ")));
  const Soup smooth = parse_obj(read_file(file("smooth.OBJ")));
  EXPECT_EQ(smooth.coordinates.size(), off.coordinates.size());
  expect_same_faces(off, smooth);
}

TEST_F(Cli, PlyRoundTrip)
{
  write_file(file("in.off"), mixed_mesh_off()); // quads and an isolated vertex
  const Soup off = parse_off(read_file(file("in.off")));
  ok("smooth --iterations 0 " + q(file("in.off")) + " " + q(file("in.ply")));
  const Soup ply = parse_ply(read_file(file("in.ply")));
  expect_same_coordinates(off, ply);
  expect_same_faces(off, ply);
  ok("smooth --iterations 2 " + q(file("in.ply")) + " " + q(file("smooth.ply")));
  const Soup smooth = parse_ply(read_file(file("smooth.ply")));
  EXPECT_EQ(smooth.coordinates.size(), off.coordinates.size());
  expect_same_faces(off, smooth);
}

TEST_F(Cli, StlRoundTrip)
{
  ok("generate cubic --size 8 " + q(file("grid.off")));
  const Soup off = parse_off(read_file(file("grid.off")));
  ok("smooth --iterations 0 " + q(file("grid.off")) + " " + q(file("grid.stl")));
  const Stl stl = parse_stl(read_file(file("grid.stl")));
  EXPECT_EQ(stl.facets, off.faces.size());
  EXPECT_EQ(stl.distinct_vertices.size(), off.coordinates.size());
  // STL in, STL out: the tool merges the soup into a mesh and smooths it.
  ok("smooth --iterations 2 " + q(file("grid.stl")) + " " + q(file("smooth.stl")));
  const Stl smooth = parse_stl(read_file(file("smooth.stl")));
  EXPECT_EQ(smooth.facets, off.faces.size());
  EXPECT_EQ(smooth.distinct_vertices.size(), off.coordinates.size());
  EXPECT_NE(smooth.distinct_vertices, stl.distinct_vertices); // it did move vertices
  const Quality qu = parse_quality_json(ok("quality --json " + q(file("smooth.stl"))));
  EXPECT_EQ(qu.faces, double(off.faces.size()));
}

TEST_F(Cli, QualityJsonHasTheDocumentedKeysAndAFullHistogram)
{
  ok("generate cubic " + q(file("grid.off")));
  const Quality qu = parse_quality_json(ok("quality " + q(file("grid.off")) + " --json"));
  EXPECT_EQ(qu.faces, 2048);
  double sum = 0;
  for(const auto& bin : qu.histogram)
  {
    EXPECT_GE(bin.second, 0.0) << bin.first;
    sum += bin.second;
  }
  EXPECT_NEAR(sum, 100.0, 0.01);
  EXPECT_NEAR(qu.histogram.at("k<0"), 100.0 * qu.inverted_faces / qu.faces, 1e-9);
  EXPECT_GT(qu.inverted_faces, 0) << "jitter 0.45 should fold some triangles";
  EXPECT_LT(qu.min_quality, 0.0);
  EXPECT_LE(qu.min_quality, qu.mean_quality);
  EXPECT_LE(qu.mean_quality, 1.0);

  const std::string text = ok("quality " + q(file("grid.off")));
  for(const char* word : {"faces", "min quality", "mean quality", "inverted faces", "k < 0", "[0.8, 1]"})
    EXPECT_NE(text.find(word), std::string::npos) << word << "\n" << text;
}

TEST_F(Cli, MethodsWithTheQualityCheckDoNotWorsenTheMesh)
{
  ok("generate cubic " + q(file("cubic.off")));
  ok("generate plane --jitter 0.45 --seed 3 " + q(file("plane.off")));
  for(const char* method : {"td", "smart-laplacian", "bds"})
    for(const char* name : {"cubic.off", "plane.off"})
    {
      SCOPED_TRACE(std::string(method) + " on " + name);
      const std::string out = std::string(method) + "-" + name;
      const Quality before = parse_quality_json(ok("quality --json " + q(file(name))));
      ok("smooth --method " + std::string(method) + " --iterations 3 --quiet " + q(file(name)) + " " + q(file(out)));
      const Quality after = parse_quality_json(ok("quality --json " + q(file(out))));
      EXPECT_GE(after.min_quality, before.min_quality);
      EXPECT_LE(after.inverted_faces, before.inverted_faces);
      EXPECT_EQ(after.faces, before.faces);
    }
}

TEST_F(Cli, PlaneMeshStaysExactlyInItsPlane)
{
  ok("generate plane " + q(file("plane.off")));
  for(const char* method : {"td", "laplacian", "smart-laplacian", "angle-based", "weighted-angle-based", "bds"})
  {
    const fs::path out = file(std::string(method) + ".off");
    ok("smooth --quiet --iterations 5 --method " + std::string(method) + " " + q(file("plane.off")) + " " + q(out));
    const Soup s = parse_off(read_file(out));
    ASSERT_EQ(s.coordinates.size(), 33u * 33u);
    for(std::size_t v = 0; v < s.coordinates.size(); ++v) EXPECT_EQ(s.coordinate(v, 2), 0.0) << method << " vertex " << v;
  }
}

TEST_F(Cli, GenerateIsDeterministicAndHonoursItsOptions)
{
  ok("generate cubic " + q(file("a.off")));
  ok("generate cubic --seed 1 --jitter 0.45 --size 32 " + q(file("b.off")));
  EXPECT_EQ(read_file(file("a.off")), read_file(file("b.off")));
  ok("generate cubic --seed 2 " + q(file("c.off")));
  EXPECT_NE(read_file(file("a.off")), read_file(file("c.off")));
  const Soup a = parse_off(read_file(file("a.off")));
  EXPECT_EQ(a.coordinates.size(), 33u * 33u);
  EXPECT_EQ(a.faces.size(), 2u * 32u * 32u);

  ok("generate plane --size 4 " + q(file("plane.off")));
  const Soup plane = parse_off(read_file(file("plane.off")));
  EXPECT_EQ(plane.coordinates.size(), 25u);
  for(std::size_t v = 0; v < plane.coordinates.size(); ++v) EXPECT_EQ(plane.coordinate(v, 2), 0.0);

  ok("generate sphere --jitter 0 " + q(file("sphere.off")));
  const Soup sphere = parse_off(read_file(file("sphere.off")));
  EXPECT_EQ(sphere.coordinates.size(), 642u);
  EXPECT_EQ(sphere.faces.size(), 1280u);
}

// The default sphere (jitter 0.6) folds some triangles before the library's
// make_jittered_sphere() picks each triangle's orientation, from the jittered
// positions: Euler::add_face then refuses the misoriented ones and the mesh
// has holes. The tool refuses to write it (exit 3). Enable once the generator
// orients the faces on the unjittered sphere.
TEST_F(Cli, GenerateDefaultSphereIsAClosedMesh)
{
  ok("generate sphere " + q(file("sphere.off")));
  const Soup sphere = parse_off(read_file(file("sphere.off")));
  EXPECT_EQ(sphere.faces.size(), 1280u);
  ok("quality " + q(file("sphere.off")));
}

TEST_F(Cli, InPlaceReplacesTheInput)
{
  write_file(file("mesh.off"), mixed_mesh_off());
  const std::string before = read_file(file("mesh.off"));
  ok("smooth --in-place --quiet " + q(file("mesh.off")) + " " + q(file("mesh.off")));
  const std::string after = read_file(file("mesh.off"));
  EXPECT_NE(after, before);
  expect_same_faces(parse_off(before), parse_off(after));
  expect_no_leftover_temporaries();
}

// ---------------------------------------------------------------- compare

// Quads, triangles and an isolated vertex, compared with itself: nothing changed.
TEST_F(Cli, CompareAFileWithItselfGivesZeros)
{
  write_file(file("mixed.off"), mixed_mesh_off());
  ok("generate sphere --size 2 " + q(file("sphere.off"))); // closed: a volume
  for(const char* name : {"mixed.off", "sphere.off"})
  {
    SCOPED_TRACE(name);
    const Comparison c = parse_compare_json(ok("compare --json " + q(file(name)) + " " + q(file(name))));
    EXPECT_EQ(c.volume_change_percent, 0.0);
    for(const std::string& key : change_keys)
    {
      EXPECT_EQ(c.change.at(key).max, 0.0) << key;
      EXPECT_EQ(c.change.at(key).mean, 0.0) << key;
    }
    EXPECT_EQ(c.quality_original, c.quality_result);
    // The very object `quality --json` prints.
    EXPECT_EQ(c.quality_original + "\n", ok("quality --json " + q(file(name))));
  }
  const std::string text = ok("compare " + q(file("mixed.off")) + " " + q(file("mixed.off")));
  for(const char* word : {"volume change", "normal (deg)", "dihedral (deg)", "gaussian curvature", "mean curvature",
                          "relative deviation", "original", "result", "inverted faces", "[0.8, 1]",
                          "1 isolated left out"})
    EXPECT_NE(text.find(word), std::string::npos) << word << "\n" << text;
  // The sphere is closed: its volume change is a volume change.
  const std::string closed = ok("compare " + q(file("sphere.off")) + " " + q(file("sphere.off")));
  EXPECT_EQ(closed.find("open mesh"), std::string::npos) << closed;
}

TEST_F(Cli, CompareMeasuresASmoothing)
{
  ok("generate cubic --size 16 " + q(file("grid.off")));
  ok("smooth --quiet --method td --iterations 3 " + q(file("grid.off")) + " " + q(file("td.off")));
  const Comparison c = parse_compare_json(ok("compare --json " + q(file("grid.off")) + " " + q(file("td.off"))));
  const Change deviation = c.change.at("deviation"), relative = c.change.at("relative_deviation");
  EXPECT_GT(deviation.max, 0.0);
  EXPECT_GT(deviation.mean, 0.0);
  EXPECT_LE(deviation.mean, deviation.max);
  // Small: TD moves the vertices along the surface, not off it.
  EXPECT_LT(relative.max, 0.01);
  // Relative to the diagonal of the original's bounding box.
  const Soup grid = parse_off(read_file(file("grid.off")));
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(std::size_t v = 0; v < grid.coordinates.size(); ++v)
    for(int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], grid.coordinate(v, k));
      hi[k] = std::max(hi[k], grid.coordinate(v, k));
    }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  EXPECT_NEAR(relative.max, deviation.max / diagonal, 1e-12 * deviation.max / diagonal);
  EXPECT_NEAR(relative.mean, deviation.mean / diagonal, 1e-12 * deviation.mean / diagonal);
  for(const std::string& key : change_keys)
  {
    EXPECT_GE(c.change.at(key).max, c.change.at(key).mean) << key;
    EXPECT_GE(c.change.at(key).mean, 0.0) << key;
  }
  EXPECT_GT(c.change.at("normal_change_deg").max, 0.0);
  EXPECT_FALSE(std::isnan(c.volume_change_percent));
  // The grid is open: the table says its "volume" is none.
  const std::string table = ok("compare " + q(file("grid.off")) + " " + q(file("td.off")));
  EXPECT_NE(table.find("(open mesh: a sum of pyramids, not a volume)"), std::string::npos) << table;
  // The quality of both, as `quality --json` measures them.
  EXPECT_EQ(c.quality_original + "\n", ok("quality --json " + q(file("grid.off"))));
  EXPECT_EQ(c.quality_result + "\n", ok("quality --json " + q(file("td.off"))));
  const Quality before = parse_quality_json(c.quality_original), after = parse_quality_json(c.quality_result);
  EXPECT_GE(after.min_quality, before.min_quality);
  // The files may be of different formats: only the faces and the numbering matter.
  ok("smooth --quiet --iterations 0 " + q(file("td.off")) + " " + q(file("td.obj")));
  EXPECT_EQ(ok("compare --json " + q(file("grid.off")) + " " + q(file("td.obj"))),
            ok("compare --json " + q(file("grid.off")) + " " + q(file("td.off"))));
}

TEST_F(Cli, CompareRefusesMeshesThatDoNotMatch)
{
  ok("generate cubic --size 4 " + q(file("four.off")));
  ok("generate cubic --size 5 " + q(file("five.off")));
  // The two diagonals of a square: same counts, other faces.
  write_file(file("a.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  write_file(file("b.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 3\n3 1 2 3\n");
  for(const auto& pair : {std::make_pair("four.off", "five.off"), std::make_pair("a.off", "b.off"),
                          std::make_pair("a.off", "four.off")})
  {
    SCOPED_TRACE(std::string(pair.first) + " " + pair.second);
    for(const char* json : {"", " --json"})
    {
      const Result r = meshimprove("compare " + q(file(pair.first)) + " " + q(file(pair.second)) + json);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
      EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find("not the same mesh"), std::string::npos) << r.err;
      EXPECT_EQ(r.out, "");
    }
  }
  EXPECT_NE(meshimprove("compare " + q(file("a.off")) + " " + q(file("b.off"))).err.find("face 0"), std::string::npos);
  EXPECT_NE(meshimprove("compare " + q(file("four.off")) + " " + q(file("five.off"))).err.find("25 vertices"),
            std::string::npos);
}

// ---------------------------------------------------------------- move controls of smooth

// The two cells of the summary row that starts with `label` ("min", "mean",
// "inverted faces"): the values before and after. Empty when missing.
std::pair<std::string, std::string> summary_row(const std::string& summary, const std::string& label)
{
  std::istringstream in(summary);
  for(std::string line; std::getline(in, line);)
    if(line.rfind("  " + label + " ", 0) == 0)
    {
      const auto t = tokens_of(line.substr(label.size() + 2));
      if(t.size() == 2) return {t[0], t[1]};
    }
  return {};
}

double summary_number(const std::string& summary, const std::string& label, bool after)
{
  const auto row = summary_row(summary, label);
  EXPECT_FALSE(row.first.empty()) << "no row '" << label << "' in\n" << summary;
  return std::strtod((after ? row.second : row.first).c_str(), nullptr);
}

// The integer after `text` in the summary; -1 when `text` is missing.
// The summary's wrapped lines joined back, so that a phrase can be looked for.
std::string unwrapped(const std::string& summary)
{
  std::string s;
  for(std::size_t i = 0; i < summary.size(); ++i)
  {
    if(summary[i] != '\n') s += summary[i];
    else if(i + 4 < summary.size() && summary.compare(i + 1, 4, "    ") == 0)
    {
      s += ' ';
      i += 4;
    }
    else s += '\n';
  }
  return s;
}

long summary_count(const std::string& summary, const std::string& text)
{
  const auto at = summary.find(text);
  if(at == std::string::npos) return -1;
  return std::strtol(summary.c_str() + at + text.size(), nullptr, 10);
}

// The number of rows of the per-pass table.
std::size_t pass_rows(const std::string& summary)
{
  std::istringstream in(summary);
  std::size_t rows = 0;
  bool in_table = false;
  for(std::string line; std::getline(in, line);)
  {
    const auto t = tokens_of(line);
    if(t.size() == 3 && t[0] == "pass") in_table = true;
    else if(in_table && t.size() == 3 && std::isdigit(static_cast<unsigned char>(t[0][0]))) ++rows;
    else in_table = false;
  }
  return rows;
}

// A plain LCG in [-1, 1), enough for test meshes.
struct Lcg
{
  std::uint64_t state;
  double operator()()
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
};

// An n x n grid of [-1, 1]^2, two triangles a cell (counter-clockwise from +z,
// diagonals alternating), vertex (i, j) numbered j (n + 1) + i.
std::string grid_off(int n, const std::vector<std::array<double, 3>>& points)
{
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << points.size() << " " << 2 * n * n << " 0\n";
  for(const auto& p : points) off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if((i + j) % 2 == 0)
        off << "3 " << a << " " << b << " " << c << "\n3 " << a << " " << c << " " << d << "\n";
      else
        off << "3 " << a << " " << b << " " << d << "\n3 " << b << " " << c << " " << d << "\n";
    }
  return off.str();
}

// A roof: the planes z = 1 - y and z = 1 + y meeting at a 90-degree ridge
// along y = 0 (the grid row j = n/2). Interior vertices are jittered in x and
// y, ridge vertices in x only, then lifted onto the roof: every face lies in
// one of the planes, the only sharp edges are the n edges of the ridge.
std::string roof_off(int n)
{
  Lcg random{2024};
  const double step = 2.0 / n;
  std::vector<std::array<double, 3>> points;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      double x = -1 + step * i, y = -1 + step * j;
      if(i > 0 && i < n && j > 0 && j < n)
      {
        x += 0.3 * step * random();
        if(2 * j != n) y += 0.3 * step * random();
      }
      if(2 * j == n) y = 0;
      points.push_back({x, y, 1 - std::abs(y)});
    }
  return grid_off(n, points);
}

// A plane grid of [-1, 1]^2 with the border vertices jittered along the
// border (the corners not), and the interior vertices in the plane.
std::string plane_with_jittered_border_off(int n)
{
  Lcg random{77};
  const double step = 2.0 / n;
  std::vector<std::array<double, 3>> points;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      double x = -1 + step * i, y = -1 + step * j;
      const bool side_x = i == 0 || i == n, side_y = j == 0 || j == n;
      if(!side_x && !side_y)
      {
        x += 0.2 * step * random();
        y += 0.2 * step * random();
      }
      else if(side_x && !side_y)
        y += 0.3 * step * random(); // on x = +-1
      else if(side_y && !side_x)
        x += 0.3 * step * random(); // on y = +-1
      points.push_back({x, y, 0.0});
    }
  return grid_off(n, points);
}

const char* const move_controls[] = {"--acceptance relaxed", "--acceptance strict", "--acceptance search",
                                     "--step-halvings 3",    "--step-halvings 0",    "--max-deviation 0.01",
                                     "--max-normal-change 5", "--min-gain 0.001",    "--slide-border",
                                     "--sharp-angle 45"};

TEST_F(Cli, EveryMoveControlIsAcceptedByEveryMethod)
{
  ok("generate cubic --size 8 " + q(file("grid.off")));
  for(const char* method : {"td", "laplacian", "smart-laplacian", "angle-based", "weighted-angle-based", "bds"})
  {
    SCOPED_TRACE(method);
    for(const char* control : move_controls)
    {
      const std::string summary = ok("smooth --iterations 2 --method " + std::string(method) + " " + control + " " +
                                     q(file("grid.off")) + " " + q(file("out.off")));
      EXPECT_NE(summary.find("wrote"), std::string::npos) << control << "\n" << summary;
      EXPECT_NE(summary.find("  options: "), std::string::npos) << control << "\n" << summary;
      expect_same_faces(parse_off(read_file(file("grid.off"))), parse_off(read_file(file("out.off"))));
    }
    // All of them at once, and as --name=value.
    ok("smooth --iterations 2 --method " + std::string(method) +
       " --acceptance=relaxed --step-halvings=2 --max-deviation=0.01 --max-normal-change=5 --min-gain=0 --slide-border"
       " --sharp-angle=45 " + q(file("grid.off")) + " " + q(file("out.off")));
  }
  // The blend moves TD's candidate: td takes it, the other methods refuse it.
  for(const char* control : {"--acceptance blend", "--centroid-blend 0.3"})
  {
    EXPECT_NE(ok("smooth --iterations 2 " + std::string(control) + " " + q(file("grid.off")) + " " + q(file("out.off")))
                .find("  options: "),
              std::string::npos)
      << control;
    const Result r = meshimprove("smooth --method bds " + std::string(control) + " " + q(file("grid.off")) + " " +
                                 q(file("out.off")));
    EXPECT_EQ(r.exit_code, 1) << control;
    EXPECT_NE(r.err.find("--method td only"), std::string::npos) << control << ": " << r.err;
  }
  // The methods without the quality check say which options do nothing for them.
  const std::string summary = ok("smooth --method laplacian --acceptance relaxed --min-gain 0.1 " + q(file("grid.off")) +
                                 " " + q(file("out.off")));
  EXPECT_NE(summary.find("no quality check"), std::string::npos) << summary;
  EXPECT_NE(summary.find("--acceptance"), std::string::npos) << summary;
  EXPECT_EQ(ok("smooth --method td --acceptance relaxed --min-gain 0.1 " + q(file("grid.off")) + " " + q(file("out.off")))
              .find("no quality check"),
            std::string::npos);
}

// The summary measures IN and OUT along the reference normals of IN: 'before'
// is what `quality IN` prints, and TD's guarantee holds in those terms.
TEST_F(Cli, SummaryMeasuresBothColumnsAlongTheInputsReferenceNormals)
{
  ok("generate cubic " + q(file("grid.off")));
  const Quality input = parse_quality_json(ok("quality --json " + q(file("grid.off"))));
  for(const char* method : {"td", "smart-laplacian", "bds"})
  {
    SCOPED_TRACE(method);
    const std::string summary = ok("smooth --iterations 5 --method " + std::string(method) + " " + q(file("grid.off")) +
                                   " " + q(file("out.off")));
    char expected[64];
    std::snprintf(expected, sizeof(expected), "%.6f", input.min_quality);
    EXPECT_EQ(summary_row(summary, "min").first, expected) << summary;
    std::snprintf(expected, sizeof(expected), "%.6f", input.mean_quality);
    EXPECT_EQ(summary_row(summary, "mean").first, expected) << summary;
    EXPECT_EQ(summary_number(summary, "inverted faces", false), input.inverted_faces) << summary;
    EXPECT_GE(summary_number(summary, "min", true), summary_number(summary, "min", false)) << summary;
    EXPECT_LE(summary_number(summary, "inverted faces", true), summary_number(summary, "inverted faces", false)) << summary;
  }
}

TEST_F(Cli, MaxDeviationBoundsTheRelativeDeviation)
{
  ok("generate cubic " + q(file("grid.off")));
  // Without td's default projection onto IN, which keeps the deviation at rounding anyway.
  ok("smooth --quiet --iterations 5 --project none " + q(file("grid.off")) + " " + q(file("free.off")));
  const double unbounded =
    parse_compare_json(ok("compare --json " + q(file("grid.off")) + " " + q(file("free.off")))).change.at("relative_deviation").max;
  // 0.001, and a bound below what TD reaches unbounded, so that it has to act.
  for(const double bound : {1e-3, 1e-4})
  {
    SCOPED_TRACE(bound);
    char value[32];
    std::snprintf(value, sizeof(value), "%g", bound);
    const std::string summary = ok("smooth --iterations 5 --project none --max-deviation " + std::string(value) + " " +
                                   q(file("grid.off")) + " " + q(file("bounded.off")));
    const Comparison c = parse_compare_json(ok("compare --json " + q(file("grid.off")) + " " + q(file("bounded.off"))));
    EXPECT_LE(c.change.at("relative_deviation").max, bound + 1e-12);
    EXPECT_GT(c.change.at("relative_deviation").max, 0.0);
    const long refused = summary_count(summary, "refused by the bounds: ");
    EXPECT_GE(refused, 0) << summary;
    if(unbounded > bound) EXPECT_GT(refused, 0) << summary;
  }
  EXPECT_GT(unbounded, 1e-4) << "the tighter bound has nothing to do";
}

// With isolated vertices far away the bound stays relative to the box of the surface, as compare measures it.
TEST_F(Cli, MaxDeviationIgnoresIsolatedVertices)
{
  ok("generate cubic --size 16 " + q(file("grid.off")));
  std::string off = read_file(file("grid.off"));
  // One isolated vertex far out: appended to the vertices, counts updated.
  const Soup grid = parse_off(off);
  std::ostringstream with_isolated;
  with_isolated.precision(17);
  with_isolated << "OFF\n" << grid.coordinates.size() + 1 << " " << grid.faces.size() << " 0\n";
  for(std::size_t v = 0; v < grid.coordinates.size(); ++v)
    with_isolated << grid.coordinates[v][0] << " " << grid.coordinates[v][1] << " " << grid.coordinates[v][2] << "\n";
  with_isolated << "1000 1000 1000\n";
  for(const auto& f : grid.faces) with_isolated << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write_file(file("isolated.off"), with_isolated.str());
  // Off td's default projection onto IN, so that the bound has moves to refuse.
  const std::string summary = ok("smooth --iterations 5 --project none --max-deviation 1e-4 " + q(file("isolated.off")) +
                                 " " + q(file("bounded.off")));
  const Comparison c = parse_compare_json(ok("compare --json " + q(file("isolated.off")) + " " + q(file("bounded.off"))));
  EXPECT_LE(c.change.at("relative_deviation").max, 1e-4 + 1e-12);
  EXPECT_GT(c.change.at("relative_deviation").max, 1e-6);
  EXPECT_GT(summary_count(summary, "refused by the bounds: "), 0) << summary;
}

TEST_F(Cli, MaxNormalChangeBoundsTheNormalChange)
{
  ok("generate cubic " + q(file("grid.off")));
  ok("smooth --quiet --iterations 5 " + q(file("grid.off")) + " " + q(file("free.off")));
  EXPECT_GT(parse_compare_json(ok("compare --json " + q(file("grid.off")) + " " + q(file("free.off"))))
              .change.at("normal_change_deg").max,
            1.0)
    << "the bound has nothing to do";
  const std::string summary =
    ok("smooth --iterations 5 --max-normal-change 1 " + q(file("grid.off")) + " " + q(file("bounded.off")));
  const Comparison c = parse_compare_json(ok("compare --json " + q(file("grid.off")) + " " + q(file("bounded.off"))));
  EXPECT_LE(c.change.at("normal_change_deg").max, 1.0 + 1e-9);
  EXPECT_GT(c.change.at("normal_change_deg").max, 0.0);
  EXPECT_GT(summary_count(summary, "refused by the bounds: "), 0) << summary;
}

TEST_F(Cli, MinGainStopsTheIteration)
{
  ok("generate cubic " + q(file("grid.off")));
  // No pass gains a whole unit of mean quality: it stops after the first.
  const std::string summary = ok("smooth --iterations 5 --min-gain 1 " + q(file("grid.off")) + " " + q(file("out.off")));
  EXPECT_NE(summary.find("stopped by --min-gain after pass 1 of 5"), std::string::npos) << summary;
  EXPECT_NE(summary.find(", 1 pass,"), std::string::npos) << summary;
  EXPECT_EQ(pass_rows(summary), 1u) << summary;
  // The same as one pass without it.
  ok("smooth --quiet --iterations 1 " + q(file("grid.off")) + " " + q(file("one.off")));
  EXPECT_TRUE(read_file(file("out.off")) == read_file(file("one.off")));
  // A gain every pass reaches: all passes run, and the summary says it did not stop.
  const std::string all = ok("smooth --iterations 3 --min-gain 0 " + q(file("grid.off")) + " " + q(file("out.off")));
  EXPECT_EQ(pass_rows(all), 3u) << all;
  EXPECT_NE(all.find("--min-gain did not stop"), std::string::npos) << all;
}

TEST_F(Cli, StepHalvingKeepsShortenedMoves)
{
  ok("generate cubic " + q(file("grid.off")));
  const std::string summary =
    ok("smooth --iterations 5 --acceptance strict --step-halvings 3 " + q(file("grid.off")) + " " + q(file("halved.off")));
  EXPECT_GT(summary_count(summary, "moves kept after step halving: "), 0) << summary;
  EXPECT_LE(summary_number(summary, "inverted faces", true), summary_number(summary, "inverted faces", false)) << summary;
  // Along the output's own reference normals too.
  EXPECT_LE(parse_quality_json(ok("quality --json " + q(file("halved.off")))).inverted_faces,
            parse_quality_json(ok("quality --json " + q(file("grid.off")))).inverted_faces);
  // Without it (the paper's rule alone), no such line, and another result.
  const std::string plain = ok("smooth --iterations 5 --acceptance strict " + q(file("grid.off")) + " " + q(file("plain.off")));
  EXPECT_EQ(plain.find("step halving"), std::string::npos) << plain;
  EXPECT_NE(read_file(file("halved.off")), read_file(file("plain.off")));
}

TEST_F(Cli, SharpAngleKeepsTheRidge)
{
  const int n = 8;
  write_file(file("roof.off"), roof_off(n));
  const Soup in = parse_off(read_file(file("roof.off")));
  const std::string summary =
    ok("smooth --iterations 5 --sharp-angle 60 " + q(file("roof.off")) + " " + q(file("kept.off")));
  EXPECT_EQ(summary_count(summary, "feature edges: "), n) << summary;
  const Soup kept = parse_off(read_file(file("kept.off")));
  ASSERT_EQ(kept.coordinates.size(), in.coordinates.size());
  std::size_t ridge_moved = 0;
  for(int i = 0; i <= n; ++i)
  {
    const std::size_t v = std::size_t(n / 2 * (n + 1) + i);
    EXPECT_NEAR(kept.coordinate(v, 1), 0.0, 1e-12) << "ridge vertex " << v;
    EXPECT_NEAR(kept.coordinate(v, 2), 1.0, 1e-12) << "ridge vertex " << v;
    ridge_moved += kept.coordinate(v, 0) != in.coordinate(v, 0);
  }
  EXPECT_GT(ridge_moved, 0u) << "the ridge vertices slide along the ridge";
  // The crease itself: its dihedral angles are those of the input.
  const Comparison c = parse_compare_json(ok("compare --json " + q(file("roof.off")) + " " + q(file("kept.off"))));
  EXPECT_LT(c.change.at("dihedral_change_deg").max, 1e-6);
  EXPECT_LT(c.change.at("input_deviation").max, 1e-12);
  // Without feature edges TD rounds the ridge off, and the summary warns of it.
  const std::string rounding = ok("smooth --iterations 5 " + q(file("roof.off")) + " " + q(file("rounded.off")));
  EXPECT_NE(rounding.find("note: IN has " + std::to_string(n) + " edges sharper than 60 deg"), std::string::npos)
    << rounding;
  const Soup rounded = parse_off(read_file(file("rounded.off")));
  double lowest = 1;
  for(int i = 1; i < n; ++i) lowest = std::min(lowest, rounded.coordinate(std::size_t(n / 2 * (n + 1) + i), 2));
  EXPECT_LT(lowest, 1.0 - 1e-9);
  // The vertices stayed on the roof's faces (td's default projection), so only
  // the input deviation sees the ridge cut off: the ridge vertices of IN are now
  // off the result, by as much as the lowest ridge vertex went down (about).
  const Comparison r = parse_compare_json(ok("compare --json " + q(file("roof.off")) + " " + q(file("rounded.off"))));
  EXPECT_LT(r.change.at("relative_deviation").max, 1e-12);
  EXPECT_GT(r.change.at("input_deviation").max, 0.1 * (1.0 - lowest));
  // --sharp-angle none: no feature edge, and no note.
  const std::string none = ok("smooth --sharp-angle none " + q(file("roof.off")) + " " + q(file("out.off")));
  EXPECT_EQ(none.find("note: IN has"), std::string::npos) << none;
  EXPECT_EQ(none.find("feature edges"), std::string::npos) << none;
  EXPECT_EQ(meshimprove("smooth --sharp-angle none --max-crease-change 2 " + q(file("roof.off")) + " " +
                        q(file("out.off")))
              .exit_code,
            1);
  // The crease bound is on by default, and reported; 'inf' turns it off.
  EXPECT_NE(summary.find("max crease change 1 deg"), std::string::npos) << summary;
  const std::string tight = ok("smooth --iterations 5 --sharp-angle 60 --max-crease-change 0.5 " + q(file("roof.off")) +
                               " " + q(file("tight.off")));
  EXPECT_NE(tight.find("max crease change 0.5 deg"), std::string::npos) << tight;
  EXPECT_NE(ok("smooth --sharp-angle 60 --max-crease-change inf " + q(file("roof.off")) + " " + q(file("out.off")))
              .find("no crease bound"),
            std::string::npos);
  // An angle above the ridge's 90 degrees finds no feature edge.
  EXPECT_EQ(summary_count(ok("smooth --sharp-angle 120 " + q(file("roof.off")) + " " + q(file("out.off"))),
                          "feature edges: "),
            0);
}

// The feature edges are those of CGAL's detect_sharp_edges(), but for the
// edges of folded faces: a fold, which smoothing is to undo, is no feature
// (detect_sharp_edges() would mark the edges of every folded face of this
// plane, which are at 180 degrees).
TEST_F(Cli, SharpAngleIgnoresFolds)
{
  ok("generate plane --size 16 --jitter 0.45 --quiet " + q(file("plane.off")));
  const std::string before = ok("quality " + q(file("plane.off")));
  ASSERT_GT(summary_count(before, "inverted faces"), 0) << before;
  const std::string summary = ok("smooth --sharp-angle 60 " + q(file("plane.off")) + " " + q(file("out.off")));
  EXPECT_EQ(summary_count(summary, "feature edges: "), 0) << summary;
  EXPECT_EQ(ok("smooth " + q(file("plane.off")) + " " + q(file("out.off"))).find("note: IN has"), std::string::npos);
}

// But a sound face keeps its own normal, even one whose neighbours all turn
// away from it: the three faces of a pyramid on a plate are such faces, and
// its 3 ridges and 3 base edges are creases (at 120 and 87 degrees).
TEST_F(Cli, SharpAngleKeepsTheEdgesOfASpike)
{
  // The plate: a square around the origin, the apex above its centre.
  write_file(file("spike.off"), "OFF\n8 10 0\n"
                                "-2 -2 0\n2 -2 0\n2 2 0\n-2 2 0\n"   // 0-3 the plate's corners
                                "-0.5 -0.3 0\n0.5 -0.3 0\n0 0.5 0\n" // 4-6 the pyramid's base
                                "0 0 0.8\n"                            // 7 the apex
                                "3 4 5 7\n3 5 6 7\n3 6 4 7\n"        // the pyramid's sides
                                "3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 6\n3 3 4 6\n3 3 0 4\n");
  const std::string summary = ok("smooth --iterations 0 --sharp-angle 60 " + q(file("spike.off")) + " " +
                                 q(file("out.off")));
  EXPECT_EQ(summary_count(summary, "feature edges: "), 6) << summary;
  EXPECT_NE(unwrapped(ok("smooth --iterations 0 " + q(file("spike.off")) + " " + q(file("out.off"))))
              .find("note: IN has 6 edges sharper than 60 deg"),
            std::string::npos);
}

TEST_F(Cli, SlideBorderKeepsTheBorderOnTheSquare)
{
  const int n = 8;
  write_file(file("plane.off"), plane_with_jittered_border_off(n));
  const Soup in = parse_off(read_file(file("plane.off")));
  const auto side = [&](std::size_t v) { // 'x' on x = +-1, 'y' on y = +-1, 'c' a corner, 0 inside
    const int i = int(v) % (n + 1), j = int(v) / (n + 1);
    const bool on_x = i == 0 || i == n, on_y = j == 0 || j == n;
    return on_x && on_y ? 'c' : on_x ? 'x' : on_y ? 'y' : 0;
  };
  const std::string summary =
    ok("smooth --iterations 5 --slide-border " + q(file("plane.off")) + " " + q(file("slid.off")));
  const Soup slid = parse_off(read_file(file("slid.off")));
  ASSERT_EQ(slid.coordinates.size(), in.coordinates.size());
  std::size_t border_moved = 0;
  for(std::size_t v = 0; v < in.coordinates.size(); ++v)
  {
    const char s = side(v);
    if(s == 0) continue;
    if(s == 'c')
    {
      EXPECT_EQ(slid.coordinate(v, 0), in.coordinate(v, 0)) << "corner " << v;
      EXPECT_EQ(slid.coordinate(v, 1), in.coordinate(v, 1)) << "corner " << v;
      continue;
    }
    const int c = s == 'x' ? 0 : 1;
    EXPECT_NEAR(std::abs(slid.coordinate(v, c)), 1.0, 1e-12) << "border vertex " << v;
    EXPECT_LT(std::abs(slid.coordinate(v, 1 - c)), 1.0) << "border vertex " << v << " left its side";
    EXPECT_EQ(slid.coordinate(v, 2), 0.0);
    border_moved += slid.coordinate(v, 1 - c) != in.coordinate(v, 1 - c);
  }
  EXPECT_GT(border_moved, 0u) << summary;
  EXPECT_EQ(summary_number(summary, "inverted faces", true), 0) << summary;
  // Without it the border stays where it is.
  ok("smooth --quiet --iterations 5 " + q(file("plane.off")) + " " + q(file("fixed.off")));
  const Soup fixed = parse_off(read_file(file("fixed.off")));
  for(std::size_t v = 0; v < in.coordinates.size(); ++v)
    if(side(v) != 0)
      for(int c = 0; c < 3; ++c) EXPECT_EQ(fixed.coordinate(v, c), in.coordinate(v, c)) << "border vertex " << v;
}

TEST_F(Cli, RelaxedAcceptanceGainsAtLeastAsMuchAsStrict)
{
  ok("generate cubic " + q(file("grid.off")));
  const std::string strict =
    ok("smooth --iterations 5 --acceptance strict " + q(file("grid.off")) + " " + q(file("strict.off")));
  const std::string relaxed =
    ok("smooth --iterations 5 --acceptance relaxed " + q(file("grid.off")) + " " + q(file("relaxed.off")));
  // blend with the input-surface projection is td's default (issue 10); search and strict are other results.
  const std::string search =
    ok("smooth --iterations 5 --acceptance search " + q(file("grid.off")) + " " + q(file("search.off")));
  const std::string blend = ok("smooth --iterations 5 --acceptance blend --project input " + q(file("grid.off")) + " " +
                               q(file("blend.off")));
  const std::string by_default = ok("smooth --iterations 5 " + q(file("grid.off")) + " " + q(file("default.off")));
  EXPECT_TRUE(read_file(file("default.off")) == read_file(file("blend.off")));
  EXPECT_FALSE(read_file(file("default.off")) == read_file(file("search.off")));
  EXPECT_FALSE(read_file(file("default.off")) == read_file(file("strict.off")));
  EXPECT_NE(by_default.find("td's defaults: acceptance blend (relaxed rule, centroid fallback, candidates\n"),
            std::string::npos)
    << by_default;
  EXPECT_NE(by_default.find("0.5 of the way to the centroid), projection input"), std::string::npos) << by_default;
  EXPECT_EQ(by_default.find("  options: "), std::string::npos) << "no option given: " << by_default;
  EXPECT_NE(blend.find("acceptance blend (relaxed, centroid fallback), centroid blend 0.5"), std::string::npos) << blend;
  // --centroid-blend 0.5 is what blend adds to relaxed + the centroid fallback; 0 takes it away.
  ok("smooth --quiet --iterations 5 --acceptance blend --centroid-blend 0 --project input " + q(file("grid.off")) + " " +
     q(file("blend0.off")));
  EXPECT_FALSE(read_file(file("blend0.off")) == read_file(file("blend.off")));
  EXPECT_NE(search.find("acceptance search (relaxed, centroid fallback"), std::string::npos) << search;
  for(const std::string* s : {&search, &blend})
  {
    EXPECT_LE(summary_number(*s, "inverted faces", true), summary_number(*s, "inverted faces", false)) << *s;
    EXPECT_GT(summary_number(*s, "mean", true), summary_number(strict, "mean", true)) << strict << *s;
  }
  // strict stays every other method's default.
  ok("smooth --quiet --iterations 5 --method smart-laplacian " + q(file("grid.off")) + " " + q(file("sl_default.off")));
  ok("smooth --quiet --iterations 5 --method smart-laplacian --acceptance strict " + q(file("grid.off")) + " " +
     q(file("sl_strict.off")));
  EXPECT_TRUE(read_file(file("sl_default.off")) == read_file(file("sl_strict.off")));
  EXPECT_LE(summary_number(relaxed, "inverted faces", true), summary_number(relaxed, "inverted faces", false)) << relaxed;
  EXPECT_GE(summary_number(relaxed, "mean", true), summary_number(strict, "mean", true)) << strict << relaxed;
  std::cout << "mean quality after 5 passes: strict " << summary_row(strict, "mean").second << ", relaxed "
            << summary_row(relaxed, "mean").second << "; inverted: strict " << summary_row(strict, "inverted faces").second
            << ", relaxed " << summary_row(relaxed, "inverted faces").second << " (of "
            << summary_row(strict, "inverted faces").first << ")" << std::endl;
}

// --widest-partners (issue 10): td's candidate from the two widest partners of
// every neighbour. 1 is the paper's rule and td's default, so giving it changes
// nothing; 2 gives another result, and the summary and the report say so.
TEST_F(Cli, WidestPartnersTwoChangesTdAndOneIsTheDefault)
{
  ok("generate plane --size 12 " + q(file("plane.off")));
  const std::string io = " " + q(file("plane.off")) + " ";
  const std::string by_default = ok("smooth --iterations 3" + io + q(file("default.off")));
  const std::string one = ok("smooth --iterations 3 --widest-partners 1" + io + q(file("one.off")));
  const std::string two = ok("smooth --iterations 3 --widest-partners 2 --report " + q(file("two.json")) + io +
                             q(file("two.off")));
  EXPECT_EQ(read_file(file("one.off")), read_file(file("default.off")));
  EXPECT_NE(read_file(file("two.off")), read_file(file("default.off")));
  expect_same_faces(parse_off(read_file(file("plane.off"))), parse_off(read_file(file("two.off"))));
  // The summary lists the setting only when it is not the paper's rule; td's defaults stay blend and input.
  EXPECT_EQ(one.find("widest partners"), std::string::npos) << one;
  EXPECT_EQ(one.find("  options: "), std::string::npos) << one;
  EXPECT_NE(two.find("  options: widest partners 2\n"), std::string::npos) << two;
  EXPECT_NE(two.find("td's defaults: acceptance blend"), std::string::npos) << two;
  EXPECT_LE(summary_number(two, "inverted faces", true), summary_number(two, "inverted faces", false)) << two;
  const std::string json = read_file(file("two.json"));
  EXPECT_NE(json.find(", \"widest_partners\": 2, "), std::string::npos) << json;
  EXPECT_EQ(json_number(json, "widest_partners"), 2) << json;
  EXPECT_EQ(json_number(json, "centroid_blend"), 0.5) << json;
  // With the paper's TD too (strict, no projection): 1 is what it always did, 2 differs.
  const std::string paper = " --iterations 3 --acceptance strict --project none" + io;
  ok("smooth --quiet" + paper + q(file("paper.off")));
  ok("smooth --quiet --widest-partners=1" + paper + q(file("paper1.off")));
  ok("smooth --quiet --widest-partners=2" + paper + q(file("paper2.off")));
  EXPECT_EQ(read_file(file("paper1.off")), read_file(file("paper.off")));
  EXPECT_NE(read_file(file("paper2.off")), read_file(file("paper.off")));
  // The text report names it next to the centroid blend.
  ok("smooth --quiet --iterations 1 --widest-partners 2 --report " + q(file("two.txt")) + io + q(file("t.off")));
  const std::string text = read_file(file("two.txt"));
  EXPECT_NE(text.find("\n  acceptance  blend, centroid blend 0.5, widest partners 2\n"), std::string::npos) << text;
  expect_no_leftover_temporaries();
}

TEST_F(Cli, WidestPartnersTakesOneOrTwoWithTdOnly)
{
  ok("generate plane --size 6 --quiet " + q(file("plane.off")));
  const std::string io = " " + q(file("plane.off")) + " " + q(file("out.off"));
  for(const char* value : {"0", "3", "x", "-1", "1.5", ""})
  {
    const Result r = meshimprove("smooth --widest-partners '" + std::string(value) + "'" + io);
    EXPECT_EQ(r.exit_code, 1) << value;
    ASSERT_EQ(r.err_lines().size(), 1u) << value << ": " << r.err;
    EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("'--widest-partners'"), std::string::npos) << value << ": " << r.err;
    EXPECT_NE(r.err.find("[1, 2]"), std::string::npos) << value << ": " << r.err;
    EXPECT_FALSE(fs::exists(file("out.off"))) << value;
  }
  for(const char* method : {"laplacian", "smart-laplacian", "bds"})
  {
    const Result r = meshimprove("smooth --method " + std::string(method) + " --widest-partners 2" + io);
    EXPECT_EQ(r.exit_code, 1) << method;
    ASSERT_EQ(r.err_lines().size(), 1u) << method << ": " << r.err;
    EXPECT_NE(r.err.find("'--widest-partners'"), std::string::npos) << method << ": " << r.err;
    EXPECT_NE(r.err.find("--method td only"), std::string::npos) << method << ": " << r.err;
    EXPECT_FALSE(fs::exists(file("out.off"))) << method;
  }
  const std::string help = ok("smooth --help");
  EXPECT_NE(help.find("\n  --widest-partners N "), std::string::npos) << help;
  EXPECT_NE(ok("--help").find("[--widest-partners N]"), std::string::npos);
  expect_no_leftover_temporaries();
}

// ---------------------------------------------------------------- errors

struct Error_case
{
  const char* name;
  const char* input_name;    // written into the scratch directory unless null
  const char* input_content;
  const char* arguments;     // IN and OUT stand for the input and output paths
  int expected_exit_code;
};

const char* const triangle_with_nan = "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n";
// A pentagon around an interior vertex, so that the quality check meets it.
const char* const pentagon_mesh = "OFF\n7 4 0\n0 0 0\n1 0 0\n0.5 0.87 0\n-0.5 0.87 0\n-1 0 0\n-0.5 -0.87 0\n"
                                  "0.5 -0.87 0\n3 0 1 2\n3 0 2 3\n3 0 3 4\n5 0 4 5 6 1\n";
const char* const good_triangles = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
// Four quads around the interior vertex 4.
const char* const quad_star = "OFF\n9 4 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1.2 1.1 0\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n"
                              "4 0 1 4 3\n4 1 2 5 4\n4 3 4 7 6\n4 4 5 8 7\n";

const Error_case error_cases[] = {
  {"missing file", nullptr, nullptr, "smooth IN OUT", 2},
  {"empty file", "in.off", "", "smooth IN OUT", 2},
  {"garbage text", "in.off", "this is not a mesh at all\n", "smooth IN OUT", 2},
  {"garbage obj", "in.obj", "this is not a mesh at all\n", "smooth IN OUT", 2},
  {"NaN coordinate", "in.off", triangle_with_nan, "smooth IN OUT", 2},
  {"NaN coordinate, quality", "in.off", triangle_with_nan, "quality IN", 2},
  {"index out of range", "in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", "smooth IN OUT", 2},
  {"non-manifold soup", "in.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 0 1 3\n", "smooth IN OUT", 2},
  {"pentagon face", "in.off", pentagon_mesh, "smooth --method td IN OUT", 3},
  {"pentagon face, quality", "in.off", pentagon_mesh, "quality IN", 3},
  {"unknown method", "in.off", good_triangles, "smooth --method nonsense IN OUT", 1},
  {"angle-based on quads", "in.off", quad_star, "smooth --method angle-based IN OUT", 3},
  {"weighted angle-based on quads", "in.off", quad_star, "smooth --method weighted-angle-based IN OUT", 3},
  {"no thread", "in.off", good_triangles, "smooth --threads 0 IN OUT", 1},
  {"bad threads", "in.off", good_triangles, "smooth --threads two IN OUT", 1},
  {"threads without a value", "in.off", good_triangles, "smooth IN OUT --threads", 1},
  {"compare without RESULT", "in.off", good_triangles, "compare IN", 1},
  {"compare, missing RESULT file", "in.off", good_triangles, "compare IN OUT", 2},
  {"compare, unknown extension", "in.off", good_triangles, "compare IN OUT.xyz", 1},
  {"compare, unknown option", "in.off", good_triangles, "compare --frobnicate IN IN", 1},
  {"compare, NaN coordinate", "in.off", triangle_with_nan, "compare IN IN", 2},
  {"unknown option", "in.off", good_triangles, "smooth --frobnicate IN OUT", 1},
  {"bad iterations", "in.off", good_triangles, "smooth --iterations 2x IN OUT", 1},
  {"missing OUT", "in.off", good_triangles, "smooth IN", 1},
  {"unknown command", "in.off", good_triangles, "polish IN OUT", 1},
  {"unknown extension", "in.off", good_triangles, "smooth IN OUT.xyz", 1},
  {"quads to STL", "in.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "smooth IN OUT.stl", 4},
  {"missing output directory", "in.off", good_triangles, "smooth IN OUT/out.off", 4},
  {"bad generate kind", nullptr, nullptr, "generate torus OUT", 1},
  // The move controls of smooth.
  {"unknown acceptance", "in.off", good_triangles, "smooth --acceptance lax IN OUT", 1},
  {"acceptance in capitals", "in.off", good_triangles, "smooth --acceptance STRICT IN OUT", 1},
  {"acceptance without a value", "in.off", good_triangles, "smooth IN OUT --acceptance", 1},
  {"negative step halvings", "in.off", good_triangles, "smooth --step-halvings -1 IN OUT", 1},
  {"too many step halvings", "in.off", good_triangles, "smooth --step-halvings 65 IN OUT", 1},
  {"fractional step halvings", "in.off", good_triangles, "smooth --step-halvings 1.5 IN OUT", 1},
  {"negative deviation", "in.off", good_triangles, "smooth --max-deviation -0.001 IN OUT", 1},
  {"deviation not a number", "in.off", good_triangles, "smooth --max-deviation small IN OUT", 1},
  {"infinite deviation", "in.off", good_triangles, "smooth --max-deviation inf IN OUT", 1},
  {"NaN deviation", "in.off", good_triangles, "smooth --max-deviation nan IN OUT", 1},
  {"deviation with a unit", "in.off", good_triangles, "smooth --max-deviation 1% IN OUT", 1},
  {"normal change above 180", "in.off", good_triangles, "smooth --max-normal-change 181 IN OUT", 1},
  {"negative normal change", "in.off", good_triangles, "smooth --max-normal-change -1 IN OUT", 1},
  {"normal change without a value", "in.off", good_triangles, "smooth IN OUT --max-normal-change", 1},
  {"negative gain", "in.off", good_triangles, "smooth --min-gain -0.1 IN OUT", 1},
  {"gain above 2", "in.off", good_triangles, "smooth --min-gain 2.5 IN OUT", 1},
  {"gain not a number", "in.off", good_triangles, "smooth --min-gain x IN OUT", 1},
  {"slide-border with a value", "in.off", good_triangles, "smooth --slide-border=yes IN OUT", 1},
  {"sharp angle 0", "in.off", good_triangles, "smooth --sharp-angle 0 IN OUT", 1},
  {"sharp angle above 180", "in.off", good_triangles, "smooth --sharp-angle 200 IN OUT", 1},
  {"sharp angle not a number", "in.off", good_triangles, "smooth --sharp-angle sixty IN OUT", 1},
  {"crease change without sharp angle", "in.off", good_triangles, "smooth --max-crease-change 1 IN OUT", 1},
  {"negative crease change", "in.off", good_triangles, "smooth --sharp-angle 60 --max-crease-change -1 IN OUT", 1},
  {"crease change not a number", "in.off", good_triangles, "smooth --sharp-angle 60 --max-crease-change one IN OUT", 1},
  {"bad jitter", nullptr, nullptr, "generate cubic --jitter -1 OUT", 1},
};

TEST_F(Cli, ErrorsGiveOneLineAndANonZeroExitAndNoOutput)
{
  for(const Error_case& c : error_cases)
  {
    SCOPED_TRACE(c.name);
    const fs::path in = file(c.input_name ? c.input_name : "does-not-exist.off");
    if(c.input_name) write_file(in, c.input_content);
    // "IN" is the input; "OUT", "OUT.ext", "OUT/name" are paths under out.off, out.ext, out/name.
    std::string args;
    for(const std::string& token : tokens_of(c.arguments))
    {
      if(token == "IN") args += " " + q(in);
      else if(token.rfind("OUT", 0) == 0) args += " " + q(file(token == "OUT" ? "out.off" : "out" + token.substr(3)));
      else args += " " + token;
    }
    const Result r = meshimprove(args);
    EXPECT_EQ(r.exit_code, c.expected_exit_code) << args << "\nstderr: " << r.err;
    EXPECT_GT(r.exit_code, 0);
    EXPECT_LT(r.exit_code, 128) << "killed by a signal?";
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("meshimprove: error: ", 0), 0u) << lines[0];
    EXPECT_EQ(r.out, "");
    for(const char* output : {"out.off", "out.xyz", "out.stl", "out"}) EXPECT_FALSE(fs::exists(file(output))) << output;
    expect_no_leftover_temporaries();
    if(c.input_name)
    {
      EXPECT_EQ(read_file(in), c.input_content) << "the input was modified";
      fs::remove(in);
    }
  }
}

TEST_F(Cli, ErrorMessagesSayWhatIsWrong)
{
  write_file(file("nan.off"), triangle_with_nan);
  EXPECT_NE(meshimprove("quality " + q(file("nan.off"))).err.find("vertex 1"), std::string::npos);
  write_file(file("oor.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  EXPECT_NE(meshimprove("quality " + q(file("oor.off"))).err.find("polygon 0"), std::string::npos);
  write_file(file("penta.off"), pentagon_mesh);
  EXPECT_NE(meshimprove("smooth " + q(file("penta.off")) + " " + q(file("out.off"))).err.find("5 sides"),
            std::string::npos);
  EXPECT_NE(meshimprove("quality " + q(file("missing.off"))).err.find("no such file"), std::string::npos);
  write_file(file("quads.off"), quad_star);
  EXPECT_NE(meshimprove("smooth --method angle-based " + q(file("quads.off")) + " " + q(file("out.off"))).err.find("triangle"),
            std::string::npos);
  // The option and what it takes.
  write_file(file("good.off"), good_triangles);
  const std::string io = " " + q(file("good.off")) + " " + q(file("out.off"));
  for(const auto& [args, words] : std::vector<std::pair<std::string, std::vector<std::string>>>{
        {"--acceptance lax", {"'--acceptance'", "strict, relaxed, blend or search", "'lax'"}},
        {"--centroid-blend 1.5", {"'--centroid-blend'", "[0, 1]", "'1.5'"}},
        {"--widest-partners 3", {"'--widest-partners'", "[1, 2]", "'3'"}},
        {"--step-halvings 65", {"'--step-halvings'", "[0, 64]", "'65'"}},
        {"--max-deviation -1", {"'--max-deviation'", ">= 0", "'-1'"}},
        {"--max-deviation 1e400", {"'--max-deviation'", "'1e400'", "beyond the largest double"}},
        {"--min-gain -1e400", {"'--min-gain'", "'-1e400'", "beyond the largest double"}},
        {"--max-normal-change 181", {"'--max-normal-change'", "[0, 180]", "'181'"}},
        {"--min-gain 3", {"'--min-gain'", "[0, 2]", "'3'"}},
        {"--sharp-angle 0", {"'--sharp-angle'", "(0, 180]", "'0'"}},
        {"--slide-border=1", {"'--slide-border'", "no value"}}})
  {
    const std::string err = meshimprove("smooth " + args + io).err;
    for(const std::string& word : words) EXPECT_NE(err.find(word), std::string::npos) << args << ": " << err;
  }
  // A number below the smallest double is that number to rounding (0 or a subnormal): taken.
  for(const char* tiny : {"1e-400", "1e-320", "-1e-400"})
    EXPECT_EQ(meshimprove(std::string("smooth --quiet --max-deviation ") + tiny + io).exit_code, 0) << tiny;
  // OUT under a path that is a file, not a directory; OUT under no directory at all.
  EXPECT_NE(meshimprove("smooth " + q(file("good.off")) + " " + q(file("good.off") / "out.off")).err.find(
              "'" + file("good.off").string() + "' is not a directory"),
            std::string::npos);
  EXPECT_NE(meshimprove("smooth " + q(file("good.off")) + " " + q(file("none") / "out.off")).err.find("does not exist"),
            std::string::npos);
  // An option given without its value takes the next argument: the message says which.
  const Result taken = meshimprove("smooth --iterations" + io);
  EXPECT_EQ(taken.exit_code, 1);
  EXPECT_NE(taken.err.find("option '--iterations' took '" + file("good.off").string() + "' as its value"),
            std::string::npos)
    << taken.err;
}

// Input the readers refuse rather than read part of: a file that goes on
// after what its header announces, an OBJ face corner that is not an index
// (CGAL's reader takes "f 1 2 x 4" for the triangle 1 2 x... and "3.7" for 3);
// OBJ indices are told in the file's numbering, from 1.
TEST_F(Cli, FilesWithMoreThanTheyAnnounceOrBadObjCornersAreRefused)
{
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const auto refused = [&](const std::string& name, const std::string& content, const std::string& words) {
    write_file(file(name), content);
    const Result r = meshimprove("smooth " + q(file(name)) + " " + q(file("out.off")));
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(file("out.off"))) << name;
  };
  refused("extra.off", "OFF\n4 1 0\n" + square + "3 0 1 2\n3 0 2 3\n", "goes on after the 1 face ");
  refused("extra.ply",
          "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + square + "3 0 1 2\n3 0 2 3\n",
          "goes on after the elements");
  std::string obj;
  for(const char* v : {"v 0 0 0\n", "v 1 0 0\n", "v 1 1 0\n", "v 0 1 0\n"}) obj += v;
  refused("letter.obj", obj + "f 1 2 3 x 4\n", "'x' is not a vertex index");
  refused("fraction.obj", obj + "f 1 2 3.7\n", "'3.7' is not a vertex index");
  refused("zero.obj", obj + "f 0 1 2\n", "face 1 (OBJ numbers faces and vertices from 1) refers to vertex 0");
  refused("beyond.obj", obj + "f 2 4 5\n", "refers to vertex 5, but the file has 4 vertices");
  refused("back.obj", "v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 1 0\n", "counted back from the 2 vertices before it");
  // A tab between corners: CGAL's reader alone would take "f 1 2<tab>3 4" for a triangle.
  write_file(file("tab.obj"), obj + "f 1 2\t3 4\n");
  EXPECT_NE(ok("quality " + q(file("tab.obj"))).find("min quality      1"), std::string::npos);
  // What is valid still reads: corners with /vt/vn parts, and indices counted back.
  write_file(file("fine.obj"), obj + "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf -4 -2 -1\n");
  EXPECT_EQ(summary_count(ok("quality " + q(file("fine.obj"))), "faces"), 2);
}


// Only positions and faces are written: the summary names what IN had besides.
TEST_F(Cli, SmoothSaysWhatItDoesNotWriteBack)
{
  write_file(file("c.off"), "COFF\n4 2 0\n0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 0 255 0\n0 1 0 0 0 255\n"
                            "3 0 1 2 9 9 9\n3 0 2 3\n");
  EXPECT_NE(unwrapped(ok("smooth " + q(file("c.off")) + " " + q(file("c_out.off"))))
              .find("the vertex colours and the face colours"),
            std::string::npos);
  write_file(file("t.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\ng part\nusemtl steel\nf 1/1 2/1 3/1\n");
  const std::string obj = unwrapped(ok("smooth " + q(file("t.obj")) + " " + q(file("t_out.obj"))));
  for(const char* what : {"the texture coordinates", "the groups and objects", "the materials"})
    EXPECT_NE(obj.find(what), std::string::npos) << what << "\n" << obj;
  write_file(file("p.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int "
                            "vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                            "end_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n0 1\n");
  const std::string ply = unwrapped(ok("smooth " + q(file("p.ply")) + " " + q(file("p_out.ply"))));
  EXPECT_NE(ply.find("the vertex properties red"), std::string::npos) << ply;
  EXPECT_NE(ply.find("the edge elements"), std::string::npos) << ply;
  // A plain file: no note.
  write_file(file("good.off"), good_triangles);
  EXPECT_EQ(ok("smooth " + q(file("good.off")) + " " + q(file("g_out.off"))).find("not written"), std::string::npos);
}

// STL cannot hold an isolated vertex, and OUT must be a file the rename can replace.
TEST_F(Cli, OutputsThatWouldLoseTheMeshAreRefused)
{
  write_file(file("iso.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n3 0 1 2\n");
  const Result stl = meshimprove("smooth " + q(file("iso.off")) + " " + q(file("iso.stl")));
  EXPECT_EQ(stl.exit_code, 4) << stl.err;
  EXPECT_NE(stl.err.find("vertex 3 is on no face"), std::string::npos) << stl.err;
  EXPECT_FALSE(fs::exists(file("iso.stl")));
#ifdef __unix__
  ASSERT_EQ(::mkfifo(file("fifo.off").c_str(), 0600), 0);
  const Result fifo = meshimprove("smooth " + q(file("iso.off")) + " " + q(file("fifo.off")));
  EXPECT_EQ(fifo.exit_code, 4) << fifo.err;
  EXPECT_NE(fifo.err.find("not a regular file"), std::string::npos) << fifo.err;
  EXPECT_FALSE(fs::is_regular_file(file("fifo.off")));
#endif
}

TEST_F(Cli, OutputSameAsInputNeedsInPlace)
{
  write_file(file("mesh.off"), mixed_mesh_off());
  const std::string before = read_file(file("mesh.off"));
  fs::create_directories(file("sub"));
  // The same file under two spellings.
  for(const std::string& out : {q(file("mesh.off")), q(file("sub/../mesh.off"))})
  {
    const Result r = meshimprove("smooth " + q(file("mesh.off")) + " " + out);
    EXPECT_EQ(r.exit_code, 1);
    ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u);
    EXPECT_NE(r.err.find("--in-place"), std::string::npos);
    EXPECT_EQ(read_file(file("mesh.off")), before);
  }
  expect_no_leftover_temporaries();
}

TEST_F(Cli, NoCommandIsAnError)
{
  const Result r = meshimprove("");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.err_lines().size(), 1u);
  EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u);
}

// ---------------------------------------------------------------- pictures, reports, progress, projection

struct Png_header
{
  bool signature = false, ends_with_iend = false;
  std::uint32_t width = 0, height = 0;
};

// The PNG signature, the size in the IHDR chunk (the first, as the format
// requires) and the IEND chunk at the end.
Png_header png_header(const std::string& bytes)
{
  Png_header h;
  const std::string signature = "\x89PNG\r\n\x1a\n";
  h.signature = bytes.compare(0, signature.size(), signature) == 0;
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for(std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  if(bytes.size() >= 24 && bytes.compare(12, 4, "IHDR") == 0)
  {
    h.width = be32(16);
    h.height = be32(20);
  }
  h.ends_with_iend = bytes.size() >= 12 && bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
  return h;
}

// Mean of |z - (4 x^3 + 6 y^3)| over the vertices of an OFF file: how far a
// smoothed cubic grid (generate cubic) is from its analytic surface, along z.
double mean_cubic_height_error(const std::string& off)
{
  const Soup soup = parse_off(off);
  double sum = 0;
  for(const auto& c : soup.coordinates)
  {
    const double x = std::stod(c[0]), y = std::stod(c[1]), z = std::stod(c[2]);
    sum += std::abs(z - (4 * x * x * x + 6 * y * y * y));
  }
  return soup.coordinates.empty() ? std::nan("") : sum / double(soup.coordinates.size());
}

// The number before `suffix` in `text` (after the last space before it); -1 when missing.
long number_before(const std::string& text, const std::string& suffix)
{
  const auto at = text.find(suffix);
  if(at == std::string::npos) return -1;
  const auto space = text.rfind(' ', at - 1);
  return std::stol(text.substr(space + 1, at - space - 1));
}

bool built_with(const Cli& cli, const std::string& feature);

TEST_F(Cli, VersionListsTheFeaturesOfTheBuild)
{
  const std::string version = ok("--version");
  EXPECT_EQ(version.rfind("meshimprove ", 0), 0u) << version;
  for(const char* feature : {"threads ", "png ", "jet "})
    EXPECT_NE(version.find(feature), std::string::npos) << feature << " in " << version;
}

TEST_F(Cli, HelpDocumentsRenderReportPngProjectAndTheProgressBar)
{
  const std::string help = ok("--help");
  for(const char* word : {"render", "--report", "--png", "--project", "progress bar", "terminal"})
    EXPECT_NE(help.find(word), std::string::npos) << word;
  const std::string render = ok("render --help");
  for(const char* word : {"Usage: meshimprove render IN OUT.png", "800 x 600", "Examples:", "Exit codes", "--quiet"})
    EXPECT_NE(render.find(word), std::string::npos) << word;
  EXPECT_EQ(ok("help render"), render);
  const std::string smooth = ok("smooth --help");
  for(const char* option : {"--report", "--png", "--project"})
  {
    EXPECT_NE(smooth.find("\n  " + std::string(option) + " "), std::string::npos) << option;
    EXPECT_NE(smooth.substr(smooth.find("Examples:")).find(std::string(option) + " "), std::string::npos) << option;
  }
  for(const char* word : {"none", "tangent", "jet", "--method td only", "fell", "progress bar", "1200 x 600"})
    EXPECT_NE(smooth.find(word), std::string::npos) << word;
}

TEST_F(Cli, RenderWritesADeterministicPngOfTheDocumentedSize)
{
  if(!built_with(*this, "png")) GTEST_SKIP() << "built without zlib";
  ok("generate sphere --size 2 --quiet " + q(file("sphere.off")));
  const std::string said = ok("render " + q(file("sphere.off")) + " " + q(file("sphere.png")));
  EXPECT_NE(said.find("wrote"), std::string::npos) << said;
  EXPECT_NE(said.find("320 faces"), std::string::npos) << said;
  const std::string png = read_file(file("sphere.png"));
  const Png_header h = png_header(png);
  EXPECT_TRUE(h.signature);
  EXPECT_TRUE(h.ends_with_iend);
  EXPECT_EQ(h.width, 800u);
  EXPECT_EQ(h.height, 600u);
  // The same mesh, the same picture; another mesh, another picture.
  EXPECT_EQ(ok("render --quiet " + q(file("sphere.off")) + " " + q(file("again.png"))), "");
  EXPECT_EQ(read_file(file("again.png")), png);
  ok("smooth --quiet --iterations 3 " + q(file("sphere.off")) + " " + q(file("smoothed.off")));
  ok("render --quiet " + q(file("smoothed.off")) + " " + q(file("smoothed.png")));
  EXPECT_NE(read_file(file("smoothed.png")), png);
  expect_no_leftover_temporaries();
}

TEST_F(Cli, RenderTakesQuadsAndOtherPolygons)
{
  if(!built_with(*this, "png")) GTEST_SKIP() << "built without zlib";
  write_file(file("mixed.off"), mixed_mesh_off());
  const std::string said = ok("render " + q(file("mixed.off")) + " " + q(file("mixed.png")));
  EXPECT_NE(said.find("min k"), std::string::npos) << said;
  EXPECT_EQ(png_header(read_file(file("mixed.png"))).width, 800u);
  // A pentagon has no signed quality: drawn grey, and said so.
  write_file(file("pentagon.off"), "OFF\n5 1 0\n0 0 0\n1 0 0\n1.3 1 0\n0.5 1.6 0\n-0.3 1 0\n5 0 1 2 3 4\n");
  const std::string pentagon = ok("render " + q(file("pentagon.off")) + " " + q(file("pentagon.png")));
  EXPECT_NE(pentagon.find("n/a"), std::string::npos) << pentagon;
  EXPECT_TRUE(png_header(read_file(file("pentagon.png"))).signature);
}

TEST_F(Cli, SmoothPngShowsBeforeAndAfterSideBySide)
{
  if(!built_with(*this, "png")) GTEST_SKIP() << "built without zlib";
  ok("generate cubic --size 12 --quiet " + q(file("grid.off")));
  const std::string said =
    ok("smooth --iterations 3 --png " + q(file("both.png")) + " " + q(file("grid.off")) + " " + q(file("out.off")));
  EXPECT_NE(said.find("wrote the picture"), std::string::npos) << said;
  const Png_header h = png_header(read_file(file("both.png")));
  EXPECT_TRUE(h.signature);
  EXPECT_TRUE(h.ends_with_iend);
  EXPECT_EQ(h.width, 1200u);
  EXPECT_EQ(h.height, 600u);
  // The picture does not change the mesh.
  ok("smooth --quiet --iterations 3 " + q(file("grid.off")) + " " + q(file("plain.off")));
  EXPECT_EQ(read_file(file("out.off")), read_file(file("plain.off")));
  // Zero passes: the two halves show the same mesh, which differs from 3 passes.
  ok("smooth --quiet --iterations 0 --png " + q(file("none.png")) + " " + q(file("grid.off")) + " " + q(file("o0.off")));
  EXPECT_NE(read_file(file("none.png")), read_file(file("both.png")));
  expect_no_leftover_temporaries();
}

TEST_F(Cli, SmoothReportJsonHoldsTheRunAndTheMeasuresOfCompare)
{
  ok("generate cubic --size 10 --quiet " + q(file("grid.off")));
  const std::string said = ok("smooth --iterations 4 --report " + q(file("report.json")) + " " + q(file("grid.off")) +
                              " " + q(file("out.off")));
  EXPECT_NE(said.find("wrote the report"), std::string::npos) << said;
  const std::string json = read_file(file("report.json"));
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), 1) << json;
  std::vector<std::string> keys = {"input",      "output",     "method",         "iterations",
                                   "passes",     "moves",      "free_vertices",  "projection",
                                   "projection_fallbacks", "acceptance", "centroid_blend", "widest_partners"};
  keys.insert(keys.end(), compare_keys.begin(), compare_keys.end());
  EXPECT_EQ(top_level_keys(json), keys) << json;
  EXPECT_NE(json.find("\"method\": \"td\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"projection\": \"input\""), std::string::npos) << json; // td's defaults
  EXPECT_NE(json.find("\"acceptance\": \"blend\""), std::string::npos) << json;
  EXPECT_EQ(json_number(json, "centroid_blend"), 0.5) << json;
  EXPECT_EQ(json_number(json, "widest_partners"), 1) << json; // the paper's rule, td's default too
  EXPECT_EQ(json_number(json, "iterations"), 4);
  EXPECT_EQ(json_number(json, "projection_fallbacks"), 0);
  // The passes and moves of the summary.
  long moves = 0, passes = 0;
  std::istringstream lines(said.substr(said.find("refused\n") + 8));
  for(std::string line; std::getline(lines, line) && line.find("quality") == std::string::npos;)
  {
    const auto t = tokens_of(line);
    if(t.size() != 3) break;
    ++passes;
    moves += std::stol(t[1]);
  }
  EXPECT_EQ(json_number(json, "passes"), passes);
  EXPECT_EQ(json_number(json, "moves"), moves);
  EXPECT_GT(moves, 0);
  // The measures are those of `compare --json IN OUT`, to the digit.
  std::string compare = ok("compare --json " + q(file("grid.off")) + " " + q(file("out.off")));
  ASSERT_GE(compare.size(), 3u);
  compare = compare.substr(1, compare.size() - 3); // without "{", "}\n"
  EXPECT_NE(json.find(", " + compare + "}\n"), std::string::npos) << json << "\n" << compare;
  const Comparison c = parse_compare_json(compare.insert(0, "{") + "}\n");
  EXPECT_GT(c.change.at("deviation").max, 0);
  EXPECT_NE(c.quality_original, c.quality_result);
  expect_no_leftover_temporaries();
}

TEST_F(Cli, SmoothReportTextEndsWithTheTableOfCompare)
{
  write_file(file("mixed.off"), mixed_mesh_off());
  ok("smooth --quiet --iterations 2 --report " + q(file("report.txt")) + " " + q(file("mixed.off")) + " " +
     q(file("out.off")));
  const std::string report = read_file(file("report.txt"));
  const std::string compare = ok("compare " + q(file("mixed.off")) + " " + q(file("out.off")));
  ASSERT_GT(report.size(), compare.size());
  EXPECT_EQ(report.substr(report.size() - compare.size()), compare);
  EXPECT_EQ(report.rfind("meshimprove smooth report\n", 0), 0u) << report;
  EXPECT_NE(report.find("method      td, 2 of 2 passes"), std::string::npos) << report;
  EXPECT_NE(report.find("\n  acceptance  blend, centroid blend 0.5\n"), std::string::npos) << report;
  // A report whose name ends in .JSON, in any case, is JSON.
  ok("smooth --quiet --report " + q(file("r.JSON")) + " " + q(file("mixed.off")) + " " + q(file("o2.off")));
  EXPECT_EQ(read_file(file("r.JSON")).rfind("{\"input\": ", 0), 0u);
}

TEST_F(Cli, QuietPrintsNothingWithReportPngAndProjection)
{
  ok("generate cubic --size 8 --quiet " + q(file("grid.off")));
  const std::string extra = built_with(*this, "png") ? " --png " + q(file("p.png")) : std::string();
  const std::string project = built_with(*this, "jet") ? " --project jet" : " --project tangent";
  const Result r = meshimprove("smooth --quiet --iterations 2" + project + extra + " --report " + q(file("r.json")) +
                               " " + q(file("grid.off")) + " " + q(file("out.off")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(file("out.off")));
  EXPECT_FALSE(read_file(file("r.json")).empty());
  if(!extra.empty())
  {
    EXPECT_TRUE(png_header(read_file(file("p.png"))).signature);
  }
  // Without --quiet the same run talks.
  EXPECT_NE(ok("smooth --iterations 2" + project + " " + q(file("grid.off")) + " " + q(file("o2.off"))), "");
}

TEST_F(Cli, ProgressBarOnlyOnATerminal)
{
  ok("generate cubic --size 16 --quiet " + q(file("grid.off")));
  // Piped (as every run of these tests): nothing on stderr, no carriage return.
  const Result piped = meshimprove("smooth --iterations 6 " + q(file("grid.off")) + " " + q(file("piped.off")));
  EXPECT_EQ(piped.exit_code, 0);
  EXPECT_EQ(piped.err, "");
  EXPECT_EQ(piped.out.find('\r'), std::string::npos);

  // On a pseudo-terminal: the bar, erased at the end; the same result.
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave_name = ::ptsname(master);
  const int slave = ::open(slave_name.c_str(), O_RDWR | O_NOCTTY); // kept open, so the master keeps the data
  ASSERT_GE(slave, 0);
  const auto run_on_terminal = [&](const std::string& args) {
    const std::string command = q(MESHIMPROVE) + " " + args + " >" + q(file("stdout.txt")) + " 2>" + slave_name;
    const int status = std::system(command.c_str());
    EXPECT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    std::string seen;
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    char buffer[4096];
    for(ssize_t n; (n = ::read(master, buffer, sizeof(buffer))) > 0;) seen.append(buffer, std::size_t(n));
    return seen;
  };
  const std::string bar = run_on_terminal("smooth --iterations 6 " + q(file("grid.off")) + " " + q(file("tty.off")));
  EXPECT_NE(bar.find("smooth ["), std::string::npos) << bar;
  EXPECT_NE(bar.find("100.0%"), std::string::npos) << bar;
  EXPECT_NE(bar.find("pass 6/6"), std::string::npos) << bar;
  ASSERT_GE(bar.size(), 4u);
  EXPECT_EQ(bar.substr(bar.size() - 4), "\r\x1b[K") << "erased at the end";
  EXPECT_EQ(read_file(file("tty.off")), read_file(file("piped.off")));
  // The same summary on stdout, but for the name of OUT.
  std::string summary = piped.out;
  const auto name = summary.rfind("piped.off");
  ASSERT_NE(name, std::string::npos) << summary;
  summary.replace(name, 9, "tty.off");
  EXPECT_EQ(read_file(file("stdout.txt")), summary);
  // --quiet: nothing, even on a terminal.
  EXPECT_EQ(run_on_terminal("smooth --quiet --iterations 6 " + q(file("grid.off")) + " " + q(file("q.off"))), "");
  ::close(slave);
  ::close(master);
}

TEST_F(Cli, ProjectJetStaysCloserToTheSurfaceAndReportsFallbacks)
{
  if(!built_with(*this, "jet")) GTEST_SKIP() << "built without Eigen";
  ok("generate cubic --size 24 --quiet " + q(file("grid.off")));
  // Against the paper's TD (td's default is --acceptance blend --project input, issue 10).
  const std::string base = "smooth --iterations 5 --acceptance strict " + q(file("grid.off")) + " ";
  ok(base + "--project none " + q(file("plain.off")));
  const std::string tangent = ok(base + "--project tangent " + q(file("tangent.off")));
  EXPECT_NE(tangent.find("projection tangent: "), std::string::npos) << tangent;
  const std::string said = ok(base + "--project jet --report " + q(file("jet.json")) + " " + q(file("jet.off")));
  EXPECT_NE(read_file(file("jet.off")), read_file(file("plain.off")));
  EXPECT_NE(read_file(file("tangent.off")), read_file(file("plain.off")));
  // The fallbacks: in the summary and in the report, the same number.
  ASSERT_NE(said.find("projection jet: "), std::string::npos) << said;
  const long fallbacks = number_before(said.substr(said.find("projection jet: ")), " of ");
  EXPECT_GE(fallbacks, 0) << said;
  const std::string json = read_file(file("jet.json"));
  EXPECT_NE(json.find("\"projection\": \"jet\""), std::string::npos) << json;
  EXPECT_EQ(json_number(json, "projection_fallbacks"), double(fallbacks)) << json << "\n" << said;
  EXPECT_LE(double(fallbacks), json_number(json, "free_vertices"));
  // What the projection is for: the vertices stay closer to z = 4x^3 + 6y^3.
  const double plain_error = mean_cubic_height_error(read_file(file("plain.off")));
  const double jet_error = mean_cubic_height_error(read_file(file("jet.off")));
  EXPECT_GT(plain_error, 0);
  EXPECT_LT(jet_error, plain_error);
}

TEST_F(Cli, ProjectLeavesAPlaneMeshAsPlainTdDoes)
{
  ok("generate plane --size 12 --quiet " + q(file("plane.off")));
  // The paper's TD as the baseline, and td's default acceptance (the blend) too.
  for(const char* acceptance : {"strict", "blend"})
  {
    const std::string base = "smooth --quiet --iterations 3 --acceptance " + std::string(acceptance);
    ok(base + " --project none " + q(file("plane.off")) + " " + q(file("plain.off")));
    for(const char* p : {"tangent", "jet", "input"})
    {
      if(std::string(p) == "jet" && !built_with(*this, "jet")) continue;
      ok(base + " --project " + std::string(p) + " " + q(file("plane.off")) + " " + q(file("p.off")));
      EXPECT_EQ(read_file(file("p.off")), read_file(file("plain.off"))) << acceptance << ", " << p;
    }
  }
}

TEST_F(Cli, ProjectInputKeepsTheVerticesOnTheInputFacets)
{
  ok("generate cubic --size 24 --quiet " + q(file("grid.off")));
  const std::string in = q(file("grid.off"));
  ok("smooth --quiet --project none " + in + " " + q(file("td.off")));
  ok("smooth --quiet --project input " + in + " " + q(file("input.off")));
  ok("smooth --quiet " + in + " " + q(file("default.off")));
  EXPECT_EQ(read_file(file("default.off")), read_file(file("input.off"))) << "input is td's default";
  // compare's deviation: the distance of the result's vertices to the faces of IN.
  const std::string td = ok("compare --json " + in + " " + q(file("td.off")));
  const std::string on_input = ok("compare --json " + in + " " + q(file("input.off")));
  const double td_deviation = json_number(td, "max", td.find("\"relative_deviation\""));
  const double deviation = json_number(on_input, "max", on_input.find("\"relative_deviation\""));
  EXPECT_GT(td_deviation, 1e-6) << td;       // td's vertices leave the facets of the cubic surface...
  EXPECT_LT(deviation, 1e-12) << on_input;   // ...these stay on them, to rounding
  // and the quality still rises
  EXPECT_GT(json_number(on_input, "mean_quality", on_input.find("\"quality_result\"")),
            json_number(on_input, "mean_quality", on_input.find("\"quality_original\"")));
}

TEST_F(Cli, BadRenderReportPngAndProjectValuesGiveOneLineErrors)
{
  ok("generate cubic --size 4 --quiet " + q(file("grid.off")));
  const std::string in = q(file("grid.off")), out = q(file("out.off"));
  const std::vector<std::tuple<std::string, int, std::string>> cases = {
    {"smooth --method bds --project jet " + in + " " + out, 1, "--method td only"},
    {"smooth --method laplacian --project none " + in + " " + out, 1, "--method td only"},
    {"smooth --project sideways " + in + " " + out, 1, "none, tangent, jet or input"},
    {"smooth --project " + in + " " + out, 1, "expected IN and OUT"},
    {"smooth --png " + q(file("p.jpg")) + " " + in + " " + out, 1, ".png"},
    {"smooth --report " + out + " " + in + " " + out, 1, "--report"},
    {"smooth --report " + in + " " + in + " " + out, 1, "--report"},
    {"smooth --report= " + in + " " + out, 1, "needs a file name"},
    {"smooth --report " + q(file("r.json")) + " --png " + q(file("r.json")) + " " + in + " " + out, 1, "--png"},
    {"smooth --report " + q(file("missing/r.json")) + " " + in + " " + out, 4, "does not exist"},
    {"smooth --png " + q(file("missing/p.png")) + " " + in + " " + out, 4, "does not exist"},
    {"render " + in, 1, "expected IN and OUT.png"},
    {"render " + in + " " + q(file("x.jpg")), 1, ".png"},
    {"render " + in + " " + q(file("missing/x.png")), 4, "does not exist"},
    {"render " + q(file("nothing.off")) + " " + q(file("x.png")), 2, "nothing.off"},
    {"render --json " + in + " " + q(file("x.png")), 1, "unknown option '--json'"},
  };
  for(const auto& [args, code, word] : cases)
  {
    const Result r = meshimprove(args);
    EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("meshimprove: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(word), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << args;
    // Checked before any work: nothing written.
    EXPECT_FALSE(fs::exists(file("out.off"))) << args;
    EXPECT_FALSE(fs::exists(file("x.png"))) << args;
  }
  expect_no_leftover_temporaries();
}

// Whether `meshimprove --version` lists `feature` as "yes".
bool built_with(const Cli&, const std::string& feature)
{
  const std::string command = q(MESHIMPROVE) + " --version";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if(pipe == nullptr) return false;
  std::string text;
  char buffer[256];
  for(std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) text.append(buffer, n);
  ::pclose(pipe);
  return text.find(feature + " yes") != std::string::npos;
}

} // namespace

// A mesh whose vertices are all on the border has nothing to move: the
// summary says why no pass ran, and the file is written unchanged.
TEST_F(Cli, SmoothWithNoFreeVertexSaysSo)
{
  write_file(file("triangle.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string summary = ok("smooth " + q(file("triangle.off")) + " " + q(file("out.off")));
  EXPECT_NE(summary.find("0 passes (no free vertex)"), std::string::npos) << summary;
  expect_same_faces(parse_off(read_file(file("triangle.off"))), parse_off(read_file(file("out.off"))));
}
