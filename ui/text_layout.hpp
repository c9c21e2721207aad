// Where text wraps: at spaces and line breaks only. ImGui's own wrapping also breaks after
// '.', ',' and ';', which splits a number ("1." / "83e-15") across lines.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace hullscope::ui {

// The lines of `text` in a width of `width`, `measure(line)` giving a line's width: each as
// [begin, end) offsets, without the spaces and line breaks between them. A word wider than
// the width stands on a line of its own.
template <class Measure>
std::vector<std::pair<std::size_t, std::size_t>> wrap_at_spaces(std::string_view text, float width, Measure&& measure) {
    std::vector<std::pair<std::size_t, std::size_t>> lines;
    std::size_t start = 0;
    do {
        const std::size_t line_end = std::min(text.find('\n', start), text.size());
        std::size_t end = std::min(text.find(' ', start), line_end);
        while (end < line_end) {  // take the next word while the line still fits
            const std::size_t next = std::min(text.find(' ', end + 1), line_end);
            if (measure(text.substr(start, next - start)) > width) break;
            end = next;
        }
        lines.emplace_back(start, end);
        start = end;
        while (start < line_end && text[start] == ' ') ++start;
        if (start == line_end && line_end < text.size()) ++start;  // past the line break
    } while (start < text.size());
    return lines;
}

}  // namespace hullscope::ui
