#include "base/manifest.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "base/output_errors.h"

namespace vtol::base {
namespace {

namespace fs = std::filesystem;
constexpr int kFormat = 1;

std::string& InvocationText() {
  static std::string text = "vtolsim";
  return text;
}

// Quotes a word for a POSIX shell when it needs it, so the command can be pasted back.
std::string ShellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789-_./=:,+@%") == std::string::npos) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

const std::string* Manifest::OwnerOf(const std::string& relative) const {
  for (const auto& [name, output] : outputs) {
    if (output.files.count(relative)) return &name;
  }
  return nullptr;
}

bool Manifest::OwnsUnmodified(const fs::path& dir, const std::string& relative) const {
  const std::string* owner = OwnerOf(relative);
  if (!owner) return false;
  const std::optional<FileRecord> now = RecordBelow(dir, relative);
  return now && *now == outputs.at(*owner).files.at(relative);
}

std::map<std::string, FileRecord> Manifest::AllFiles() const {
  std::map<std::string, FileRecord> all;
  for (const auto& [name, output] : outputs) all.insert(output.files.begin(), output.files.end());
  return all;
}

std::optional<Manifest> ReadManifest(const fs::path& dir) {
  const fs::path path = dir / kManifestName;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) return std::nullopt;
  const auto refuse = [&](const std::string& why) -> OutputRefused {
    return OutputRefused(Quoted(path) + " " + why +
                         ", so vtolsim cannot tell which files there it wrote; remove it to "
                         "treat the directory as not vtolsim's, or write elsewhere");
  };
  if (!fs::is_regular_file(fs::symlink_status(path, error))) throw refuse("is not a file");
  const std::string text = ReadWholeFile(path, "manifest");
  Manifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("vtolsim_manifest").get<int>() != kFormat) throw refuse("has an unknown format");
    for (const auto& [name, o] : j.at("outputs").items()) {
      OutputRecord& r = m.outputs[name];
      r.command = o.value("command", "");
      r.version = o.value("version", "");
      r.written_utc = o.value("written_utc", "");
      for (const auto& [file, f] : o.at("files").items()) {
        if (!IsOutputPath(file)) throw refuse("lists '" + file + "', not a file in it");
        r.files[file] = {f.at("bytes").get<std::uintmax_t>(), f.at("mtime_ns").get<int64_t>()};
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw refuse(std::string("is not a valid manifest (") + e.what() + ")");
  }
  return m;
}

std::string ManifestText(const Manifest& m) {
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& [name, r] : m.outputs) {
    nlohmann::json files = nlohmann::json::object();
    for (const auto& [file, f] : r.files)
      files[file] = {{"bytes", f.bytes}, {"mtime_ns", f.mtime_ns}};
    outputs[name] = {{"command", r.command},
                     {"version", r.version},
                     {"written_utc", r.written_utc},
                     {"files", files}};
  }
  return nlohmann::json{{"vtolsim_manifest", kFormat}, {"outputs", outputs}}.dump(2) + "\n";
}

bool IsOutputPath(const std::string& relative) {
  const fs::path p(relative);
  if (relative.empty() || relative == "." || p.is_absolute() ||
      p.lexically_normal().generic_string() != relative || p.filename() == kManifestName ||
      relative.back() == '/') {
    return false;
  }
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

namespace {

std::optional<FileRecord> RecordOfStat(const struct stat& s) {
  if (!S_ISREG(s.st_mode)) return std::nullopt;
  return FileRecord{static_cast<std::uintmax_t>(s.st_size),
                    static_cast<int64_t>(s.st_mtim.tv_sec) * 1000000000 + s.st_mtim.tv_nsec};
}

// A descriptor of the directory holding root/relative, each directory on the way opened
// without following a link; -1 when one is missing or a link. Sets *name to the last part.
int OpenParentBelow(const fs::path& root, const std::string& relative, std::string* name) {
  int fd = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const fs::path rel(relative);
  for (auto part = rel.begin(); fd >= 0 && std::next(part) != rel.end(); ++part) {
    const int next = ::openat(fd, part->c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    ::close(fd);
    fd = next;
  }
  *name = rel.filename().string();
  return fd;
}

}  // namespace

std::optional<FileRecord> RecordOf(const fs::path& file) {
  struct stat s {};
  if (::lstat(file.c_str(), &s) != 0) return std::nullopt;
  return RecordOfStat(s);
}

std::optional<FileRecord> RecordBelow(const fs::path& root, const std::string& relative) {
  std::string name;
  const int fd = OpenParentBelow(root, relative, &name);
  if (fd < 0) return std::nullopt;
  struct stat s {};
  const bool found = ::fstatat(fd, name.c_str(), &s, AT_SYMLINK_NOFOLLOW) == 0;
  ::close(fd);
  return found ? RecordOfStat(s) : std::nullopt;
}

bool UnlinkBelow(const fs::path& root, const std::string& relative, const FileRecord& expected) {
  std::string name;
  const int fd = OpenParentBelow(root, relative, &name);
  if (fd < 0) return false;
  struct stat s {};
  const bool removed = ::fstatat(fd, name.c_str(), &s, AT_SYMLINK_NOFOLLOW) == 0 &&
                       RecordOfStat(s) == expected && ::unlinkat(fd, name.c_str(), 0) == 0;
  ::close(fd);
  return removed;
}

void SetInvocation(int argc, const char* const* argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) {
    if (i) text += ' ';
    text += ShellWord(argv[i]);
  }
  InvocationText() = text;
}

const std::string& Invocation() {
  return InvocationText();
}

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace vtol::base
