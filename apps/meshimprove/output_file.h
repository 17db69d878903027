// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The side outputs of meshimprove (the --report and --png files, the picture of
// `render`), written as the meshes are: to a hidden temporary file next to the
// target, flushed to disk, then renamed onto it, so that a reader sees the old
// file or the complete new one, and an interrupted run leaves no half file.

#ifndef MESHIMPROVE_OUTPUT_FILE_H
#define MESHIMPROVE_OUTPUT_FILE_H

#include "cli_args.h"
#include "mesh_io.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#ifdef MESHIMPROVE_HAS_POSIX
#include <unistd.h>
#endif

namespace meshimprove {

// Whether `path` ends in `extension` (".png"), in any case.
inline bool has_extension(const std::string& path, const std::string& extension)
{
  std::string ext = fs::path(path).extension().string();
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == extension;
}

// Writes `size` bytes at `data` to `path` atomically; exit code 4 on failure.
inline void write_bytes_atomically(const void* data, std::size_t size, const std::string& path)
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

  {
    std::ofstream os(temporary, std::ios::out | std::ios::binary | std::ios::trunc);
    if(!os) throw fail("cannot create the temporary file " + in_quotes(temporary_name));
    os.write(static_cast<const char*>(data), std::streamsize(size));
    os.close();
    if(os.fail()) throw fail("cannot write the temporary file " + in_quotes(temporary_name));
  }
  if(!detail::sync_file(temporary)) throw fail("cannot flush the written data to disk");
  const fs::file_status old_status = fs::status(target, ec);
  if(!ec && fs::exists(old_status)) fs::permissions(temporary, old_status.permissions(), ec);
  fs::rename(temporary, target, ec);
  if(ec) throw fail("cannot replace the file: " + ec.message());
  detail::pending_temporary[0] = '\0';
}

inline void write_text_atomically(const std::string& text, const std::string& path)
{
  write_bytes_atomically(text.data(), text.size(), path);
}

} // namespace meshimprove

#endif // MESHIMPROVE_OUTPUT_FILE_H
