// Files embedded in the library at build time (see embed_files.cmake).
#pragma once

#include <span>
#include <string_view>

namespace hullscope::embedded {

// The text of shaders/NAME ("points.vert"); empty if there is no such file.
std::string_view shader(std::string_view name);
// The TrueType font for captions and labels (DejaVu Sans, when found at configure time);
// empty if none was embedded (ImGui's own font is used then).
std::span<const unsigned char> font();

}  // namespace hullscope::embedded
