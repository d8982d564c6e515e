#include "io/file_util.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/huge_pages.hpp"

namespace helix::io {

void require_readable_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec) throw Error::input(path, "cannot open: " + ec.message());
  if (std::filesystem::is_directory(status))
    throw Error::input(path, "cannot read: " + std::generic_category().message(EISDIR));
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw Error::input(path, std::string("cannot open: ") + std::strerror(errno));
}

std::vector<char> read_file_bytes(const std::string& path) {
  require_readable_file(path);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error::input(path, std::string("cannot open: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error::input(path, "cannot determine the file size");
  // Huge pages before the first touch: a 10 M-sample recording is 400 MB, and 4 KiB faults on
  // it cost more than decoding it (core/huge_pages.hpp).
  std::vector<char> bytes;
  bytes.reserve(static_cast<std::size_t>(size));
  advise_huge_pages(bytes.data(), bytes.capacity());
  bytes.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(bytes.data(), size))
    throw Error::input(path, std::string("read failed: ") + std::strerror(errno));
  return bytes;
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write_body) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error::device(path, std::string("cannot create: ") + std::strerror(errno));
    try {
      write_body(out);
    } catch (...) {
      // A writer that refuses its input must not leave a half-written temporary behind.
      out.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw Error::device(path, std::string("write failed: ") + std::strerror(errno));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error::device(path, "cannot rename " + tmp + ": " + ec.message());
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace helix::io
