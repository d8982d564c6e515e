#pragma once
/// The one directory the server reads and writes (SPEC §6): every client-given path is resolved
/// here, and refused when it is absolute, climbs with "..", or resolves (through symlinks) outside.

#include <filesystem>
#include <string>
#include <vector>

namespace helix::web {

class DataDir {
 public:
  /// Creates the directory when missing. Throws Error::device when it cannot be created.
  explicit DataDir(const std::string& path);

  const std::filesystem::path& root() const { return root_; }

  /// The absolute path of `relative` inside the root. Throws HttpError 403 naming `where` for an
  /// empty, absolute or NUL-containing path, a ".." component, or a path whose existing part
  /// resolves outside the root. The file itself need not exist.
  std::filesystem::path resolve(const std::string& relative, const std::string& where) const;

  /// `absolute` relative to the root ("scans/x/recording.hxs"), generic separators.
  std::string relative(const std::filesystem::path& absolute) const;

  /// True when `p`, with every symlink resolved, is the root or inside it.
  bool contains(const std::filesystem::path& p) const;

  /// Regular files under `folder` (relative; "" = the root), at most `max_depth` folders deep,
  /// sorted by relative path; symlinks that resolve outside the root are skipped.
  std::vector<std::filesystem::path> list_files(const std::string& folder, int max_depth) const;

 private:
  std::filesystem::path root_;  ///< canonical
};

/// True for a scan id of docs/api.md: [A-Za-z0-9][A-Za-z0-9._-]{0,79}.
bool is_valid_id(const std::string& id);

}  // namespace helix::web
