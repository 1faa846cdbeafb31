#pragma once
// Input validation shared by the VTU writer and the snapshot: a bad index would otherwise be
// an out-of-bounds read deep inside VTK.
#include <string>

#include "oristudio/render/render.h"

namespace oristudio::render::detail {

/// Throws std::runtime_error (prefixed by `what`) unless `f` is self-consistent.
void check_frame(const Frame& f, const std::string& what);

}  // namespace oristudio::render::detail
