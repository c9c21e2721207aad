// Structural goldens: the whole event stream of a few small inputs (tests/golden/inputs), as JSON
// lines, compared exactly with tests/golden/events/*.jsonl. An algorithm change shows up here as
// a plain text diff (the first differing line is printed) before any pixel of the image goldens
// moves. HULLSCOPE_UPDATE_GOLDENS=1 rewrites them on purpose; look at the diff before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hullscope/event_json.hpp"
#include "hullscope/point_io.hpp"
#include "hullscope/quickhull.hpp"

namespace fs = std::filesystem;

namespace hullscope {
namespace {

const fs::path kGoldens = fs::path(HULLSCOPE_TEST_DATA_DIR).parent_path() / "golden";

bool updating() {
    const char* v = std::getenv("HULLSCOPE_UPDATE_GOLDENS");
    return v && std::string(v) == "1";
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

class EventGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(EventGolden, StreamIsExactlyTheGolden) {
    const std::string name = GetParam();
    const PointSet set = read_points((kGoldens / "inputs" / (name + ".txt")).string());
    HullOptions options;
    options.input_dimension = set.dimension;
    EventLog log;
    const Hull hull = QuickHull3D().build(set.points, options, &log);
    ASSERT_EQ(hull.status, HullStatus::Ok) << hull.message;
    std::string actual;
    for (const Event& e : log.events()) actual += event_to_json(e).dump() + "\n";

    const fs::path golden = kGoldens / "events" / (name + ".jsonl");
    if (updating()) {
        fs::create_directories(golden.parent_path());
        std::ofstream(golden, std::ios::binary) << actual;
        GTEST_SKIP() << "rewrote " << golden;
    }
    std::ifstream in(golden, std::ios::binary);
    ASSERT_TRUE(in) << "no golden " << golden << " (HULLSCOPE_UPDATE_GOLDENS=1 writes it)";
    std::stringstream expected;
    expected << in.rdbuf();
    const auto want = lines_of(expected.str()), got = lines_of(actual);
    for (std::size_t i = 0; i < std::min(want.size(), got.size()); ++i)
        ASSERT_EQ(got[i], want[i]) << golden << ": event " << i << " (line " << i + 1 << ") differs";
    ASSERT_EQ(got.size(), want.size()) << golden << ": the number of events differs";
}

// A ball (no merges), a lattice (coplanar merges), clusters (repairs and requeues), a 2-D square
// and a flat disc (the 2-D run and the coplanar fall-back).
INSTANTIATE_TEST_SUITE_P(Inputs, EventGolden,
                         ::testing::Values("ball200", "lattice3", "clusters100", "square100", "disc150"));

}  // namespace
}  // namespace hullscope
