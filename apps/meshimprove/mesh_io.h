// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh input and output of meshimprove. Files are read as polygon soups and
// written back from the same soup, so that the output has exactly the faces
// of the input, in the same order, with the same vertex numbering: only the
// coordinates change. Going through a Surface_mesh and CGAL's mesh writers
// would renumber vertices and drop isolated ones.

#ifndef MESHIMPROVE_MESH_IO_H
#define MESHIMPROVE_MESH_IO_H

#include "cli_args.h"
#include "off_reader.h"
#include "ply_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#if __has_include(<unistd.h>)
#include <fcntl.h>
#include <unistd.h>
#define MESHIMPROVE_HAS_POSIX 1
#endif

namespace meshimprove {

namespace fs = std::filesystem;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

struct Polygon_soup
{
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  // What the file holds besides the positions and the faces' corners ("the
  // vertex colours", ...): the tool does not write it back, and says so.
  std::vector<std::string> not_kept;
};

enum class Format { off, obj, ply, stl };

inline const char* format_name(Format f)
{
  switch(f)
  {
    case Format::off: return "OFF";
    case Format::obj: return "OBJ";
    case Format::ply: return "PLY";
    case Format::stl: return "STL";
  }
  return "?";
}

// The format of a file, from its extension, whatever its case.
inline std::optional<Format> format_of(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if(ext == ".off") return Format::off;
  if(ext == ".obj") return Format::obj;
  if(ext == ".ply") return Format::ply;
  if(ext == ".stl") return Format::stl;
  return std::nullopt;
}

// Checked up front, before any file is touched, so a typo in an extension
// costs nothing.
inline Format require_format(const std::string& path, const std::string& command)
{
  const std::optional<Format> f = format_of(path);
  if(!f)
    throw usage_error(command, "cannot tell the format of '" + path +
                                 "' from its extension (supported: .off, .obj, .ply, .stl)");
  return *f;
}

// CGAL's readers and writers report problems on std::cerr, and some report
// progress on std::cout; the tool promises one error line and a clean stdout,
// so both are caught while CGAL works, and the last line CGAL wrote on
// std::cerr (its final complaint) may become part of our message.
class Capture_cgal_output
{
public:
  Capture_cgal_output()
    : saved_cerr_(std::cerr.rdbuf(cerr_buffer_.rdbuf())), saved_cout_(std::cout.rdbuf(cout_buffer_.rdbuf()))
  {}
  ~Capture_cgal_output()
  {
    std::cerr.rdbuf(saved_cerr_);
    std::cout.rdbuf(saved_cout_);
  }
  Capture_cgal_output(const Capture_cgal_output&) = delete;
  Capture_cgal_output& operator=(const Capture_cgal_output&) = delete;

  std::string last_error_line() const
  {
    std::istringstream in(cerr_buffer_.str());
    std::string line, last;
    while(std::getline(in, line))
    {
      line.erase(0, line.find_first_not_of(" \t\r"));
      while(!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
      if(!line.empty()) last = line;
    }
    if(last.size() > 200) last = last.substr(0, 200) + "...";
    return last;
  }

private:
  std::ostringstream cerr_buffer_, cout_buffer_;
  std::streambuf* saved_cerr_;
  std::streambuf* saved_cout_;
};

inline std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

namespace detail {

inline std::vector<std::string> tokens_of(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for(std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

// Empty when `token` is a finite number, else what is wrong with it: the OFF
// and PLY readers' check, which (unlike the stream extraction CGAL's readers
// use) tells "nan", "inf" and overflow from a number.
inline std::string coordinate_problem(const std::string& token)
{
  double v = 0;
  return reader_detail::parse_coordinate(token, v);
}

// The lines of a text file without comments ('#' to the end of the line) and
// without blank lines.
inline std::vector<std::string> content_lines(std::istream& in)
{
  std::vector<std::string> lines;
  for(std::string line; std::getline(in, line);)
  {
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    // The whitespace of `>>`, so that every kept line has a token.
    if(line.find_first_not_of(" \t\r\v\f\n") != std::string::npos) lines.push_back(line);
  }
  return lines;
}

inline std::string diagnose_obj(std::istream& in)
{
  std::size_t vertex = 0;
  for(const std::string& line : content_lines(in))
  {
    const std::vector<std::string> t = tokens_of(line);
    if(t[0] != "v") continue;
    if(t.size() < 4) return "vertex " + std::to_string(vertex) + " has fewer than 3 coordinates";
    for(std::size_t c = 1; c <= 3; ++c)
    {
      const std::string problem = coordinate_problem(t[c]);
      if(!problem.empty()) return "vertex " + std::to_string(vertex) + ": " + problem;
    }
    ++vertex;
  }
  return std::string();
}

// OBJ, before CGAL's reader, which takes "f 1 2 x 4" for the triangle 1 2 and
// "3.7" for 3: every face corner must be a vertex index (1 to the number of
// vertices, or -1 to minus it, counted back), with optional /vt/vn parts.
// Also lists what the file holds that is not written back. Returns the
// problem, or an empty string.
// A face of an OBJ file that is not what it should be (check_obj()).
struct Obj_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

inline std::string check_obj(std::istream& in, std::vector<std::string>& not_kept)
{
  const std::vector<std::string> lines = content_lines(in);
  long long vertices = 0;
  for(const std::string& line : lines) vertices += tokens_of(line)[0] == "v";
  bool texture = false, normals = false, groups = false, materials = false, smoothing = false, colours = false,
       points = false;
  std::size_t face = 0;
  long long seen = 0; // vertices so far: a negative index counts back from them
  for(const std::string& line : lines)
  {
    const std::vector<std::string> t = tokens_of(line);
    if(t[0] == "v")
    {
      ++seen;
      // "v x y z w" has a weight (ignored by the reader too); more are colours.
      colours = colours || t.size() > 5;
    }
    points = points || t[0] == "p";
    texture = texture || t[0] == "vt";
    normals = normals || t[0] == "vn";
    groups = groups || t[0] == "g" || t[0] == "o";
    materials = materials || t[0] == "usemtl" || t[0] == "mtllib";
    smoothing = smoothing || t[0] == "s";
    if(t[0] != "f") continue;
    for(std::size_t k = 1; k < t.size(); ++k)
    {
      const std::string index = t[k].substr(0, t[k].find('/'));
      char* end = nullptr;
      errno = 0;
      const long long i = index.empty() ? 0 : std::strtoll(index.c_str(), &end, 10);
      // Faces and vertices both numbered from 1 here, as in the file.
      const std::string where = "face " + std::to_string(face + 1) + " (OBJ numbers faces and vertices from 1)";
      if(index.empty() || *end != '\0' || errno != 0) return where + ": " + in_quotes(t[k]) + " is not a vertex index";
      if(i == 0 || i > vertices)
        return where + " refers to vertex " + std::to_string(i) + ", but the file has " + std::to_string(vertices) +
               (vertices == 1 ? " vertex" : " vertices");
      if(i < -seen)
        return where + " refers to vertex " + std::to_string(i) + ", counted back from the " + std::to_string(seen) +
               (seen == 1 ? " vertex" : " vertices") + " before it";
    }
    ++face;
  }
  if(texture) not_kept.push_back("the texture coordinates");
  if(normals) not_kept.push_back("the vertex normals");
  if(groups) not_kept.push_back("the groups and objects");
  if(materials) not_kept.push_back("the materials");
  if(smoothing) not_kept.push_back("the smoothing groups");
  if(colours) not_kept.push_back("the vertex colours");
  if(points) not_kept.push_back("the point elements ('p' lines)");
  return std::string();
}

inline std::string diagnose_stl(std::istream& in)
{
  std::size_t corner = 0;
  for(std::string line; std::getline(in, line);)
  {
    const std::vector<std::string> t = tokens_of(line);
    if(t.empty() || t[0] != "vertex") continue;
    for(std::size_t c = 1; c <= 3; ++c)
    {
      const std::string problem = c < t.size() ? coordinate_problem(t[c]) : std::string("a coordinate is missing");
      if(!problem.empty())
        return "corner " + std::to_string(corner % 3) + " of facet " + std::to_string(corner / 3) + ": " + problem;
    }
    ++corner;
  }
  return std::string();
}

// Called only after a CGAL reader failed, to say why when CGAL does not
// (OFF and PLY files are read by the tool's own readers, which say why). A light second look at the
// text for the usual culprits (a coordinate that is not a finite number, a
// vertex index out of range, a truncated file); empty when it finds nothing.
inline std::string diagnose_unreadable(const std::string& bytes, Format format)
{
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  try
  {
    switch(format)
    {
      case Format::off: return std::string(); // read by read_OFF_checked, which says why
      case Format::obj: return diagnose_obj(in);
      case Format::stl: return diagnose_stl(in);
      case Format::ply: return std::string(); // read by read_PLY_checked, which says why
    }
  }
  catch(const std::exception&)
  {
  }
  return std::string();
}


// The reader of `format`: read_OFF_checked (off_reader.h) for OFF and
// read_PLY_checked (ply_reader.h) for PLY, which throw Off_error and
// Ply_error; for OBJ and STL CGAL's stream reader, with the stream modes its
// file-name readers (read_polygon_soup) set.
inline bool read_soup_of_format(const std::string& bytes, Format format, Polygon_soup& soup)
{
  const auto np = CGAL::parameters::verbose(true);
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  switch(format)
  {
    case Format::off: read_OFF_checked(bytes, soup.points, soup.polygons, &soup.not_kept); return true;
    case Format::obj:
    {
      std::istringstream text(bytes);
      const std::string problem = check_obj(text, soup.not_kept);
      if(!problem.empty()) throw Obj_error(problem);
      // CGAL's reader skips from a face corner to the next space: a tab
      // between corners would hide one. White space is white space in OBJ.
      std::string spaced = bytes;
      std::replace_if(spaced.begin(), spaced.end(), [](char c) { return c == '\t' || c == '\v' || c == '\f'; }, ' ');
      std::istringstream obj(spaced);
      CGAL::IO::set_mode(obj, CGAL::IO::ASCII);
      return CGAL::IO::read_OBJ(obj, soup.points, soup.polygons, np);
    }
    case Format::ply: read_PLY_checked(bytes, soup.points, soup.polygons, &soup.not_kept); return true;
    case Format::stl:
    {
      // Binary first, then ASCII, as CGAL's read_STL(file name) does.
      CGAL::IO::set_mode(in, CGAL::IO::BINARY);
      if(CGAL::IO::read_STL(in, soup.points, soup.polygons, np)) return true;
      soup.points.clear();
      soup.polygons.clear();
      std::istringstream text(bytes);
      CGAL::IO::set_mode(text, CGAL::IO::ASCII);
      return CGAL::IO::read_STL(text, soup.points, soup.polygons, CGAL::parameters::verbose(true).use_binary_mode(false));
    }
  }
  return false;
}

} // namespace detail

// Parses `bytes`, the whole content of the file `name` in `format`, and checks
// that it describes a polygon mesh the tool can work on. Throws
// Cli_error(exit_bad_input) saying what is wrong, prefixed with `name`.
// read_polygon_soup_checked() reads files through it; the fuzzer
// (test/fuzz/fuzz_read_smooth.cpp) calls it directly.
inline Polygon_soup read_polygon_soup_from_bytes(const std::string& bytes, Format format, const std::string& name)
{
  const auto fail = [&](const std::string& why) { return Cli_error(exit_bad_input, in_quotes(name) + ": " + why); };
  if(bytes.empty()) throw fail("the file is empty");
  Polygon_soup soup;
  bool ok = false;
  std::string reader_message;
  {
    Capture_cgal_output capture;
    try
    {
      // Verbose, so that CGAL says why it fails; the capture keeps that off the terminal.
      ok = detail::read_soup_of_format(bytes, format, soup);
    }
    catch(const Off_error& e)
    {
      throw fail(e.what());
    }
    catch(const Ply_error& e)
    {
      throw fail(e.what());
    }
    catch(const detail::Obj_error& e)
    {
      throw fail(e.what());
    }
    catch(const std::exception& e)
    {
      // CGAL's parsers can throw on malformed headers (e.g. PLY); that is bad input, not a crash.
      reader_message = e.what();
    }
    if(reader_message.empty()) reader_message = capture.last_error_line();
  }
  if(!ok)
  {
    const std::string diagnosis = detail::diagnose_unreadable(bytes, format);
    if(!diagnosis.empty()) throw fail(diagnosis);
    throw fail(std::string("cannot read the file as ") + format_name(format) + (reader_message.empty() ? "" : ": " + reader_message));
  }
  if(soup.polygons.empty()) throw fail("the mesh has no faces");

  for(std::size_t i = 0; i < soup.points.size(); ++i)
  {
    const Point& p = soup.points[i];
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw fail("vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
  }

  // Precise messages for the common defects first; CGAL's global check below
  // only says yes or no.
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    const Polygon& polygon = soup.polygons[f];
    if(polygon.size() < 3)
      throw fail("polygon " + std::to_string(f) + " has " + std::to_string(polygon.size()) + " vertices, at least 3 needed");
    for(std::size_t k = 0; k < polygon.size(); ++k)
    {
      if(polygon[k] >= soup.points.size())
        throw fail("polygon " + std::to_string(f) + " refers to vertex " + std::to_string(polygon[k]) +
                   ", but there are only " + std::to_string(soup.points.size()) + " vertices");
      if(std::find(polygon.begin(), polygon.begin() + k, polygon[k]) != polygon.begin() + k)
        throw fail("polygon " + std::to_string(f) + " uses vertex " + std::to_string(polygon[k]) + " twice");
    }
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    throw fail("not a valid polygon mesh: an edge is shared by more than two faces or by two faces of "
               "opposite orientation, or a vertex is non-manifold");
  return soup;
}

// Reads `path` and checks that it describes a polygon mesh the tool can work
// on. Throws Cli_error(exit_bad_input) saying what is wrong.
inline Polygon_soup read_polygon_soup_checked(const std::string& path)
{
  const Format format = require_format(path, std::string());
  const auto fail = [&](const std::string& why) { return Cli_error(exit_bad_input, in_quotes(path) + ": " + why); };

  std::error_code ec;
  if(!fs::exists(path, ec)) throw fail("no such file");
  if(fs::is_directory(path, ec)) throw fail("is a directory, not a mesh file");
  // A FIFO or a device would block the open or never end: only files are read.
  if(!fs::is_regular_file(path, ec)) throw fail("not a regular file");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw fail("cannot open for reading");
  std::ostringstream content;
  content << in.rdbuf();
  // rdbuf() of an empty file sets failbit on `content`: the size tells.
  if(in.bad()) throw fail("read error");
  return read_polygon_soup_from_bytes(content.str(), format, path);
}

// The soup as a Surface_mesh whose vertex i is point i, isolated points
// included, so that positions can be copied back by index after smoothing.
inline Mesh mesh_from_soup(const Polygon_soup& soup, const std::string& path)
{
  Mesh mesh;
  mesh.reserve(Mesh::size_type(soup.points.size()), Mesh::size_type(0), Mesh::size_type(soup.polygons.size()));
  for(const Point& p : soup.points) mesh.add_vertex(p);
  std::vector<Mesh::Vertex_index> corners;
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    corners.clear();
    for(std::size_t v : soup.polygons[f]) corners.push_back(Mesh::Vertex_index(Mesh::size_type(v)));
    if(mesh.add_face(corners) == Mesh::null_face())
      throw Cli_error(exit_bad_input, in_quotes(path) + ": polygon " + std::to_string(f) +
                                        " cannot be added to the mesh (non-manifold or badly oriented)");
  }
  return mesh;
}

// The positions of `mesh` back into the soup it was built from.
inline void copy_positions(const Mesh& mesh, Polygon_soup& soup)
{
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    soup.points[i] = mesh.point(Mesh::Vertex_index(Mesh::size_type(i)));
}

// A generated mesh (no removed elements, so its indices are contiguous) as a soup.
inline Polygon_soup soup_from_mesh(const Mesh& mesh)
{
  Polygon_soup soup;
  for(Mesh::Vertex_index v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  for(Mesh::Face_index f : mesh.faces())
  {
    Polygon polygon;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) polygon.push_back(std::size_t(v));
    soup.polygons.push_back(std::move(polygon));
  }
  return soup;
}

// STL stores triangles only, each with its own three points: refuse a soup it
// cannot hold before doing any work, rather than letting the writer silently
// keep three corners of each quad, or drop the isolated vertices.
inline void check_soup_fits(const Polygon_soup& soup, const std::string& path)
{
  if(format_of(path) != Format::stl) return;
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    if(soup.polygons[f].size() != 3)
      throw Cli_error(exit_cannot_write, in_quotes(path) + ": STL holds triangles only, but polygon " + std::to_string(f) +
                                           " has " + std::to_string(soup.polygons[f].size()) + " vertices");
  std::vector<bool> on_a_face(soup.points.size(), false);
  for(const Polygon& polygon : soup.polygons)
    for(std::size_t v : polygon) on_a_face[v] = true;
  for(std::size_t v = 0; v < on_a_face.size(); ++v)
    if(!on_a_face[v])
      throw Cli_error(exit_cannot_write, in_quotes(path) + ": STL holds faces only, but vertex " + std::to_string(v) +
                                           " is on no face; write OFF, OBJ or PLY to keep it");
}

// Whether `a` and `b` name the same file (through links, "./", etc.).
inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  return false;
}

// Checked before the work, so that a long run does not end in a failure that
// could have been seen at once.
inline void check_output_location(const std::string& path)
{
  std::error_code ec;
  fs::path dir = fs::path(path).parent_path();
  if(dir.empty()) dir = ".";
  if(!fs::is_directory(dir, ec))
  {
    std::error_code ec_exists;
    const bool exists = fs::exists(dir, ec_exists);
    throw Cli_error(exit_cannot_write, in_quotes(path) + (exists ? ": " + in_quotes(dir.string()) + " is not a directory"
                                                                 : ": the directory " + in_quotes(dir.string()) +
                                                                     " does not exist"));
  }
  if(fs::is_directory(path, ec)) throw Cli_error(exit_cannot_write, in_quotes(path) + ": is a directory");
  // OUT is renamed onto: a FIFO or a device there (or a link to one) would be
  // replaced by a plain file, and never see the mesh.
  if(fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw Cli_error(exit_cannot_write, in_quotes(path) + ": exists and is not a regular file");
#ifdef MESHIMPROVE_HAS_POSIX
  // The rename would replace a read-only file as long as its directory is
  // writable; a read-only OUT is a "do not touch" that must be honoured.
  if(fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw Cli_error(exit_cannot_write, in_quotes(path) + ": the file is not writable");
  if(::access(dir.c_str(), W_OK) != 0)
    throw Cli_error(exit_cannot_write, in_quotes(path) + ": the directory " + in_quotes(dir.string()) + " is not writable");
#endif
}

namespace detail {

// Name of the temporary file being written, for the signal handler: an
// interrupted run must not leave it behind. A plain char array because only
// async-signal-safe code may touch it.
inline char pending_temporary[4096] = {0};

inline void remove_pending_temporary(int signal_number)
{
#ifdef MESHIMPROVE_HAS_POSIX
  if(pending_temporary[0] != '\0') ::unlink(pending_temporary);
#endif
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

inline void install_cleanup_handlers()
{
  static bool installed = false;
  if(installed) return;
  installed = true;
  std::signal(SIGINT, remove_pending_temporary);
  std::signal(SIGTERM, remove_pending_temporary);
#ifdef SIGHUP
  std::signal(SIGHUP, remove_pending_temporary);
#endif
}

// Flushes the file's data to the disk, so that the rename below cannot
// publish a file whose content is still only in memory.
inline bool sync_file(const fs::path& path)
{
#ifdef MESHIMPROVE_HAS_POSIX
  const int fd = ::open(path.c_str(), O_RDONLY);
  if(fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
#else
  (void)path;
  return true;
#endif
}

// CGAL's own stream writers, chosen by format. Their file-name versions
// (write_polygon_soup) return before the file is closed, so a failure of the
// final flush (a full disk) would go unnoticed; with our own stream, close()
// is checked.
inline bool write_soup_to(const fs::path& path, Format format, const Polygon_soup& soup)
{
  const auto np = CGAL::parameters::stream_precision(17).use_binary_mode(false);
  std::ofstream os(path, std::ios::out | std::ios::trunc);
  if(!os) return false;
  CGAL::IO::set_ascii_mode(os);
  bool ok = false;
  switch(format)
  {
    case Format::off: ok = CGAL::IO::write_OFF(os, soup.points, soup.polygons, np); break;
    case Format::obj: ok = CGAL::IO::write_OBJ(os, soup.points, soup.polygons, np); break;
    case Format::ply: ok = CGAL::IO::write_PLY(os, soup.points, soup.polygons, np); break;
    case Format::stl: ok = CGAL::IO::write_STL(os, soup.points, soup.polygons, np); break;
  }
  os.close();
  return ok && !os.fail();
}

} // namespace detail

// Writes `path` atomically: `write(temporary)` fills a hidden temporary file
// next to `path` (with the output's extension last, which CGAL's writers and
// any reader rely on) and returns an empty string, or why it failed; the file
// is then flushed to disk and renamed onto `path`, so that readers of `path`
// see the old file or the complete new one, never half a file. A symbolic link
// is followed (its target is replaced), the replaced file's permissions are
// kept, and an interrupted run removes the temporary file. Exit code 4 on failure.
template <class Write>
void write_file_atomically(const std::string& path, const Write& write)
{
  check_output_location(path);
  std::error_code ec;
  fs::path target(path);
  if(fs::is_symlink(fs::symlink_status(target, ec)))
  {
    const fs::path resolved = fs::canonical(target, ec);
    if(!ec) target = resolved;
  }
  fs::path dir = target.parent_path();
  if(dir.empty()) dir = ".";
#ifdef MESHIMPROVE_HAS_POSIX
  const std::string unique = std::to_string(::getpid());
#else
  const std::string unique = "tmp";
#endif
  const fs::path temporary =
    dir / ("." + target.stem().string() + ".meshimprove-" + unique + target.extension().string());

  const auto fail = [&](const std::string& why) {
    fs::remove(temporary, ec);
    detail::pending_temporary[0] = '\0';
    return Cli_error(exit_cannot_write, in_quotes(path) + ": " + why);
  };

  detail::install_cleanup_handlers();
  const std::string temporary_name = temporary.string();
  if(temporary_name.size() >= sizeof(detail::pending_temporary)) throw fail("path too long");
  std::memcpy(detail::pending_temporary, temporary_name.c_str(), temporary_name.size() + 1);

  const std::string failure = write(temporary);
  if(!failure.empty()) throw fail(failure);
  if(!detail::sync_file(temporary)) throw fail("cannot flush the written data to disk");

  // Keep the permissions of the file being replaced: a rename would otherwise
  // silently reset them to the defaults.
  const fs::file_status old_status = fs::status(target, ec);
  if(!ec && fs::exists(old_status)) fs::permissions(temporary, old_status.permissions(), ec);

  fs::rename(temporary, target, ec);
  if(ec) throw fail("cannot replace the file: " + ec.message());
  detail::pending_temporary[0] = '\0';
}

// Writes the soup to `path` in ASCII with 17 significant digits, so that every
// double comes back bit for bit, atomically (write_file_atomically()).
inline void write_polygon_soup_atomically(const Polygon_soup& soup, const std::string& path)
{
  const Format format = require_format(path, std::string());
  check_output_location(path);
  check_soup_fits(soup, path);
  write_file_atomically(path, [&](const fs::path& temporary) {
    bool written = false;
    std::string detail_line;
    {
      Capture_cgal_output capture;
      try
      {
        written = detail::write_soup_to(temporary, format, soup);
      }
      catch(const std::exception& e)
      {
        detail_line = e.what();
      }
      if(detail_line.empty()) detail_line = capture.last_error_line();
    }
    if(written) return std::string();
    return "cannot write " + std::string(format_name(format)) +
           (detail_line.empty() ? std::string() : ": " + detail_line) + " (temporary file " +
           in_quotes(temporary.string()) + ")";
  });
}

} // namespace meshimprove

#endif // MESHIMPROVE_MESH_IO_H
