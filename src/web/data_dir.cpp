#include "web/data_dir.hpp"

#include <algorithm>
#include <system_error>

#include "core/error.hpp"
#include "web/http_error.hpp"

namespace helix::web {

namespace fs = std::filesystem;

DataDir::DataDir(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error::device(path, "cannot create the data directory: " + ec.message());
  root_ = fs::canonical(path, ec);
  if (ec) throw Error::device(path, "cannot resolve the data directory: " + ec.message());
}

bool DataDir::contains(const fs::path& p) const {
  std::error_code ec;
  // weakly_canonical resolves every symlink of the part that exists, so a link that points out
  // of the root is seen for what it is.
  const fs::path real = fs::weakly_canonical(p, ec);
  if (ec) return false;
  auto r = root_.begin();
  auto q = real.begin();
  for (; r != root_.end(); ++r, ++q)
    if (q == real.end() || *q != *r) return false;
  return true;
}

fs::path DataDir::resolve(const std::string& relative, const std::string& where) const {
  auto refuse = [&](const std::string& why) -> HttpError {
    return HttpError::forbidden(
        where, "path '" + relative + "' " + why + "; paths are relative to the data directory");
  };
  if (relative.empty()) throw refuse("is empty");
  if (relative.find('\0') != std::string::npos) throw refuse("contains a NUL byte");
  if (relative.find('\\') != std::string::npos) throw refuse("contains a backslash");
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name() || relative.front() == '/')
    throw refuse("is absolute");
  for (const auto& part : rel)
    if (part == "..") throw refuse("climbs out with '..'");
  fs::path full = root_ / rel;
  if (!contains(full)) throw refuse("resolves outside the data directory");
  return full.lexically_normal();
}

std::string DataDir::relative(const fs::path& absolute) const {
  return absolute.lexically_relative(root_).generic_string();
}

std::vector<fs::path> DataDir::list_files(const std::string& folder, int max_depth) const {
  std::vector<fs::path> out;
  const fs::path start = folder.empty() ? root_ : resolve(folder, "folder");
  std::error_code ec;
  if (!fs::is_directory(start, ec)) return out;
  fs::recursive_directory_iterator it(start, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() >= max_depth) it.disable_recursion_pending();
    if (it->path().filename().string().starts_with(".")) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || !contains(it->path())) continue;
    out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool is_valid_id(const std::string& id) {
  if (id.empty() || id.size() > 80) return false;
  auto alnum = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  if (!alnum(id.front())) return false;
  return std::all_of(id.begin(), id.end(),
                     [&](char c) { return alnum(c) || c == '.' || c == '_' || c == '-'; });
}

}  // namespace helix::web
