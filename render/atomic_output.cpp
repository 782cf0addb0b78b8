#include "render/atomic_output.h"

#include <unistd.h>

#include <string>

#include "render/error.h"

namespace vtol::render {

AtomicOutput::AtomicOutput(std::filesystem::path final_path, bool is_directory)
    : final_(std::move(final_path)), is_directory_(is_directory) {
  std::error_code ec;
  const std::filesystem::path parent =
      final_.has_parent_path() ? final_.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec)) {
    throw Error("cannot write '" + final_.string() + "': directory '" + parent.string() +
                "' does not exist");
  }
  if (is_directory_ && std::filesystem::exists(final_, ec) &&
      !(std::filesystem::is_directory(final_, ec) && std::filesystem::is_empty(final_, ec))) {
    throw Error("'" + final_.string() + "' exists and is not an empty directory");
  }
  // The process id keeps two concurrent renders to the same name apart.
  temp_ = final_;
  temp_ += ".partial-" + std::to_string(::getpid());
  if (is_directory_) {
    std::filesystem::remove_all(temp_, ec);
    if (!std::filesystem::create_directory(temp_, ec)) {
      throw Error("cannot create '" + temp_.string() + "': " + ec.message());
    }
  }
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(temp_, ec);
}

void AtomicOutput::Commit() {
  std::error_code ec;
  if (is_directory_) std::filesystem::remove(final_, ec);  // an empty directory only
  std::filesystem::rename(temp_, final_, ec);
  if (ec)
    throw Error("cannot rename '" + temp_.string() + "' to '" + final_.string() +
                "': " + ec.message());
  committed_ = true;
}

}  // namespace vtol::render
