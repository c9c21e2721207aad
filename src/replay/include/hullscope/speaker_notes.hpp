// The algorithm in plain words, for teaching: a sentence saying what a step does (the line
// under the caption in presentation mode), and a glossary of the terms the captions use.
// Written for a lecture hall, not for the expert captions of describe_event().
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "hullscope/events.hpp"

namespace hullscope {

// What the event does and why, in one or two plain sentences; 2-D runs (`dimension` 2) say
// edges and lines where 3-D runs say faces and planes.
std::string speaker_note(const Event& event, int dimension);

struct GlossaryEntry {
    std::string_view term;
    std::string_view meaning;
};

// The terms of the captions and notes, in the order a lecture meets them.
std::span<const GlossaryEntry> glossary();

}  // namespace hullscope
