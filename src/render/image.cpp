#include "hullscope/image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>

#include <png.h>

#include "hullscope/output_file.hpp"

namespace hullscope {

void Image::blit(const Image& src, int x, int y) {
    const int x0 = std::max(0, x), x1 = std::min(width, x + src.width);
    if (x1 <= x0) return;
    for (int row = std::max(0, y); row < std::min(height, y + src.height); ++row)
        std::memcpy(pixel(x0, row), src.pixel(x0 - x, row - y), std::size_t(x1 - x0) * 4);
}

namespace {

struct File {
    std::FILE* f;
    ~File() {
        if (f) std::fclose(f);
    }
};

// libpng reports errors by longjmp; the handlers here keep the message for the caller.
void on_png_error(png_structp png, png_const_charp message) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    if (text) *text = message;
    png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

bool fail(std::string* error, const std::string& message) {
    if (error) *error = message;
    return false;
}

}  // namespace

bool write_png(const std::string& path, const Image& image, std::string* error) {
    std::optional<OutputFile> file;
    try {
        file.emplace(path);
    } catch (const WriteError& e) {
        return fail(error, e.what());
    }
    std::string message;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return fail(error, "libpng: out of memory");
    }
    std::vector<png_byte> row(std::size_t(image.width) * 3);
    if (setjmp(png_jmpbuf(png))) {
        // A failed fwrite is libpng's "Write Error"; the system says why.
        const int system_error = std::ferror(file->stream()) ? errno : 0;
        png_destroy_write_struct(&png, &info);
        return fail(error, system_error ? write_error_message(path, system_error)
                                        : "cannot write '" + path + "': " + message);
    }
    png_init_io(png, file->stream());
    png_set_compression_level(png, 6);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* src = image.pixel(0, y);
        for (int x = 0; x < image.width; ++x)
            std::memcpy(&row[std::size_t(x) * 3], src + std::size_t(x) * 4, 3);
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    try {
        file->commit();
    } catch (const WriteError& e) {
        return fail(error, e.what());
    }
    return true;
}

bool read_png(const std::string& path, Image& image, std::string* error) {
    File file{std::fopen(path.c_str(), "rb")};
    if (!file.f) return fail(error, "cannot read '" + path + "': " + std::strerror(errno));
    std::string message;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        return fail(error, "libpng: out of memory");
    }
    // Everything with a destructor exists before setjmp, so a longjmp skips none of them.
    Image out;
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return fail(error, "cannot read '" + path + "': " + message);
    }
    png_init_io(png, file.f);
    png_read_info(png, info);
    // Whatever the file holds, hand back 8-bit RGBA.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    const int w = static_cast<int>(png_get_image_width(png, info));
    const int h = static_cast<int>(png_get_image_height(png, info));
    out = Image(w, h);
    rows.resize(h);
    for (int y = 0; y < h; ++y) rows[y] = out.pixel(0, y);
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    image = std::move(out);
    return true;
}

ImageDifference compare_images(const Image& expected, const Image& actual, const ImageMatchRule& rule) {
    ImageDifference r;
    if (expected.width != actual.width || expected.height != actual.height) {
        r.same_size = false;
        r.share = 1;
        return r;
    }
    r.picture = Image(actual.width, actual.height);
    for (std::size_t i = 0; i < actual.rgba.size(); i += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(actual.rgba[i + c] - expected.rgba[i + c]));
        r.worst = std::max(r.worst, d);
        const bool differs = d > rule.channel_tolerance;
        r.pixels += differs;
        for (int c = 0; c < 3; ++c) r.picture.rgba[i + c] = static_cast<std::uint8_t>(expected.rgba[i + c] / 3);
        if (differs) r.picture.rgba[i] = 255, r.picture.rgba[i + 1] = 0, r.picture.rgba[i + 2] = 0;
        r.picture.rgba[i + 3] = 255;
    }
    const std::size_t all = actual.rgba.size() / 4;
    r.share = all ? static_cast<double>(r.pixels) / static_cast<double>(all) : 0;
    return r;
}

}  // namespace hullscope
