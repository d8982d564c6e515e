#pragma once
/// Whole-file reads and crash-safe writes, with errors that name the file.

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace helix::io {

/// Throws Error::input naming `path` and the OS error when it is not a file that can be read: it
/// does not exist, is a directory, or cannot be opened (exit 3 for every verb, docs/errors.md).
void require_readable_file(const std::string& path);

/// Reads the whole file. Throws Error::input naming the file when it cannot be opened or read.
std::vector<char> read_file_bytes(const std::string& path);

/// Writes through `write_body` into `path.tmp`, then renames over `path`, so a reader never sees a
/// half-written output. Throws Error::device naming the file on any I/O failure.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write_body);

/// The extension in lower case, without the dot ("ply" for "a/b.PLY"); empty when there is none.
std::string lower_extension(const std::string& path);

}  // namespace helix::io
