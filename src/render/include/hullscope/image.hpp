// An RGBA8 image, rows top to bottom, and PNG files through libpng.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hullscope {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, first row at the top

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}
    std::uint8_t* pixel(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (std::size_t(y) * width + x) * 4;
    }
    // Copies src into this image with its top-left corner at (x, y), clipped.
    void blit(const Image& src, int x, int y);
};

// Writes an 8-bit RGB PNG (alpha dropped: frames are opaque). The bytes depend only on the
// pixels: fixed compression settings, no time or text chunks. Written whole or not at all
// (OutputFile). False with *error on failure.
bool write_png(const std::string& path, const Image& image, std::string* error = nullptr);
// Reads any PNG as RGBA8. False with *error on failure.
bool read_png(const std::string& path, Image& image, std::string* error = nullptr);

// The rule by which a picture matches a golden one, the same for `render --compare` and the
// project's own golden tests: at most `max_share` of the pixels differ by more than
// `channel_tolerance` (of 255) in some colour channel. The same GL renderer gives identical
// pixels; the tolerance absorbs small rasterisation differences between Mesa versions.
struct ImageMatchRule {
    int channel_tolerance = 16;
    double max_share = 0.002;  // 0.2%
};

struct ImageDifference {
    bool same_size = true;
    std::size_t pixels = 0;  // differing by more than the tolerance
    double share = 0;        // of all pixels (1 when the sizes differ)
    int worst = 0;           // the largest channel difference
    Image picture;           // the differing pixels red over the dimmed expected image
    bool matches(const ImageMatchRule& rule) const { return same_size && share <= rule.max_share; }
};
ImageDifference compare_images(const Image& expected, const Image& actual, const ImageMatchRule& rule = {});

}  // namespace hullscope
