// GlContext: the one owner of the OSMesa offscreen context (llvmpipe, no X server, no GPU).
//
// It asks for the highest core profile Mesa offers, makes it current on the constructing
// thread, and sets the state every frame relies on (reversed-Z clip convention). All GL
// objects must be destroyed while it is alive and current, so owners declare it first.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace vtol::render {

class GlContext {
 public:
  GlContext();  // throws Error when no core profile >= 3.3 can be created
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  int major_version() const { return major_; }
  int minor_version() const { return minor_; }
  const std::string& renderer() const { return renderer_; }  // e.g. "llvmpipe (LLVM 15...)"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int major_ = 0;
  int minor_ = 0;
  std::string renderer_;
};

}  // namespace vtol::render
