// What the renderer draws, as plain arrays: it knows nothing of hulls, replays or events.
// Positions are floats in a FrameSpace: about the camera's target, in units of its view.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "hullscope/camera.hpp"

namespace hullscope {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

struct PointSprite {         // 20 bytes, uploaded as is (one vertex each)
    glm::vec3 position;
    float size_px;           // diameter
    Rgba color;
};

struct Segment {             // 32 bytes, uploaded as is (one instance each)
    glm::vec3 a, b;
    float width_px;
    Rgba color;
};

struct FaceVertex {          // 28 bytes; three a triangle
    glm::vec3 position;
    glm::vec3 normal;
    Rgba color;
};

// Layers in the order they are drawn. The depth-tested layers make the 3-D picture; the
// `top_` layers are drawn after, over everything, for what must never be hidden (the
// horizon, the extreme point, the faces that see it).
struct Scene {
    FrameSpace space;                      // what the float positions are relative to
    Rgba background{24, 27, 33, 255};
    std::vector<PointSprite> points;       // depth-tested
    std::vector<Segment> edges;            // depth-tested, a little in front of their faces
    std::vector<FaceVertex> faces;         // a closed convex surface (or a flat polygon), translucent:
                                           // back faces are drawn first, then front faces
    bool lit = true;                       // shade faces by a headlight (off for 2-D runs)
    std::vector<FaceVertex> top_faces;     // translucent fills over everything
    std::vector<Segment> top_segments;
    std::vector<PointSprite> top_points;   // markers
};

}  // namespace hullscope
