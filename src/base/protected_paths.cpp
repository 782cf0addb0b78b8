#include "base/protected_paths.h"

#include <cstdlib>
#include <system_error>

namespace vtol::base {
namespace {

namespace fs = std::filesystem;

fs::path Resolved(const fs::path& p) {
  std::error_code error;
  const fs::path r = fs::weakly_canonical(p, error);
  return error ? p.lexically_normal() : r;
}

// `ancestor` is `p` or one of the directories above it.
bool IsSameOrAbove(const fs::path& ancestor, const fs::path& p) {
  auto a = ancestor.begin();
  auto b = p.begin();
  for (; a != ancestor.end(); ++a, ++b) {
    if (a->empty()) continue;  // a trailing separator
    if (b == p.end() || *a != *b) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> WhyProtected(const fs::path& dir) {
  if (dir == dir.root_path()) return "it is the root directory";
  if (const char* home = std::getenv("HOME"); home && *home && Resolved(home) == dir) {
    return "it is your home directory";
  }
  std::error_code error;
  const fs::path cwd = fs::current_path(error);
  if (!error && IsSameOrAbove(dir, Resolved(cwd))) {
    return Resolved(cwd) == dir ? "it is the current directory" : "it holds the current directory";
  }
  return std::nullopt;
}

}  // namespace vtol::base
