#include "hullscope/polygon_mesh_io.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "hullscope/numbers.hpp"
#include "hullscope/point_io.hpp"

namespace hullscope {

namespace {

// Lines with their numbers, '#' comments dropped, blank lines skipped.
class Lines {
public:
    Lines(std::string_view text, const std::string& source) : text_(text), source_(source) {}
    // The next line's words; false at the end.
    bool next(std::vector<std::string_view>& words) {
        while (pos_ < text_.size()) {
            std::size_t end = text_.find('\n', pos_);
            if (end == std::string_view::npos) end = text_.size();
            std::string_view line = text_.substr(pos_, end - pos_);
            pos_ = end + 1;
            ++number_;
            if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
            words.clear();
            std::size_t i = 0;
            while (i < line.size()) {
                while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
                std::size_t j = i;
                while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
                if (j > i) words.push_back(line.substr(i, j - i));
                i = j;
            }
            if (!words.empty()) return true;
        }
        return false;
    }
    [[noreturn]] void fail(const std::string& problem) const {
        throw ReadError(source_ + ":" + std::to_string(number_) + ": " + problem);
    }
    double real(std::string_view word, const char* what) const {
        const std::optional<double> v = parse_real(word);
        if (!v) fail(std::string(what) + " '" + std::string(word) + "' is not a number");
        if (!std::isfinite(*v)) fail(std::string(what) + " '" + std::string(word) + "' is not finite");
        return *v;
    }
    long long whole(std::string_view word, const char* what) const {
        const std::optional<std::int64_t> v = parse_whole(word);
        if (!v) fail(std::string(what) + " '" + std::string(word) + "' is not a whole number");
        return *v;
    }

private:
    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    std::size_t number_ = 0;
};

Vec3 vertex(const Lines& lines, const std::vector<std::string_view>& w, std::size_t from) {
    if (w.size() < from + 3) lines.fail("a vertex needs x y z");
    return {lines.real(w[from], "x"), lines.real(w[from + 1], "y"), lines.real(w[from + 2], "z")};
}

PolygonMesh parse_off(Lines& lines) {
    PolygonMesh m;
    std::vector<std::string_view> w;
    if (!lines.next(w)) lines.fail("empty file: an OFF file starts with OFF");
    const std::string_view head = w[0];
    if (head.size() < 3 || head.substr(head.size() - 3) != "OFF") lines.fail("an OFF file starts with OFF, not '" + std::string(head) + "'");
    std::vector<std::string_view> counts(w.begin() + 1, w.end());
    if (counts.empty()) {
        if (!lines.next(w)) lines.fail("the counts \"nv nf ne\" are missing");
        counts = w;
    }
    if (counts.size() < 2) lines.fail("the counts line needs nv nf [ne]");
    const long long nv = lines.whole(counts[0], "vertex count"), nf = lines.whole(counts[1], "face count");
    if (nv < 0 || nf < 0 || nv > (1ll << 31) || nf > (1ll << 31)) lines.fail("counts out of range");
    for (long long i = 0; i < nv; ++i) {
        if (!lines.next(w)) lines.fail("the header says " + std::to_string(nv) + " vertices but the file ends after " + std::to_string(i));
        m.positions.push_back(vertex(lines, w, 0));
    }
    for (long long f = 0; f < nf; ++f) {
        if (!lines.next(w)) lines.fail("the header says " + std::to_string(nf) + " faces but the file ends after " + std::to_string(f));
        const long long k = lines.whole(w[0], "a face's vertex count");
        if (k < 3) lines.fail("a face of " + std::to_string(k) + " vertices (at least 3)");
        if (static_cast<long long>(w.size()) < k + 1) lines.fail("the face says " + std::to_string(k) + " vertices but lists " + std::to_string(w.size() - 1));
        std::vector<int> face;
        for (long long i = 1; i <= k; ++i) {
            const long long v = lines.whole(w[static_cast<std::size_t>(i)], "a vertex index");
            if (v < 0 || v >= nv) lines.fail("vertex index " + std::to_string(v) + " is out of range (" + std::to_string(nv) + " vertices)");
            face.push_back(static_cast<int>(v));
        }
        m.faces.push_back(std::move(face));
    }
    return m;
}

PolygonMesh parse_obj(Lines& lines) {
    PolygonMesh m;
    std::vector<std::string_view> w;
    while (lines.next(w)) {
        if (w[0] == "v") {
            m.positions.push_back(vertex(lines, w, 1));
        } else if (w[0] == "f") {
            if (w.size() < 4) lines.fail("a face of " + std::to_string(w.size() - 1) + " vertices (at least 3)");
            std::vector<int> face;
            for (std::size_t i = 1; i < w.size(); ++i) {
                const std::string_view index = w[i].substr(0, w[i].find('/'));
                long long v = lines.whole(index, "a vertex index");
                const long long n = static_cast<long long>(m.positions.size());
                v = v < 0 ? n + v : v - 1;  // negative: relative to the vertices so far
                if (v < 0 || v >= n) lines.fail("vertex index " + std::string(index) + " is out of range (" + std::to_string(n) + " vertices so far)");
                face.push_back(static_cast<int>(v));
            }
            m.faces.push_back(std::move(face));
        }
    }
    return m;
}

}  // namespace

PolygonMesh parse_polygon_mesh(std::string_view text, const std::string& source, bool obj) {
    Lines lines(text, source);
    return obj ? parse_obj(lines) : parse_off(lines);
}

PolygonMesh read_polygon_mesh(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw ReadError(path + ": cannot open: " + std::strerror(errno));
    const std::string data(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>{});
    if (file.bad()) throw ReadError(path + ": read error");
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return parse_polygon_mesh(data, path, ext == ".obj");
}

}  // namespace hullscope
