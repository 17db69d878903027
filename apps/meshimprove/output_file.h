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
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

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
  write_file_atomically(path, [&](const fs::path& temporary) {
    std::ofstream os(temporary, std::ios::out | std::ios::binary | std::ios::trunc);
    if(!os) return "cannot create the temporary file " + in_quotes(temporary.string());
    os.write(static_cast<const char*>(data), std::streamsize(size));
    os.close();
    if(os.fail()) return "cannot write the temporary file " + in_quotes(temporary.string());
    return std::string();
  });
}

inline void write_text_atomically(const std::string& text, const std::string& path)
{
  write_bytes_atomically(text.data(), text.size(), path);
}

} // namespace meshimprove

#endif // MESHIMPROVE_OUTPUT_FILE_H
