#pragma once
// SceneLimits: how large a scene may be, and what it costs. A scene beyond a limit is refused
// before anything is generated, with the limit and the cost in the message.
//
// Memory model of a mesh (per object): geometry/mesh_limits.h, with the vertex, edge and memory
// limits that mesh files are checked against as they are read.
//
// Faces and cells (built only when drawn or exported, geometry/polytope_faces.h): F polygons with
// K corners in all (a cell's faces count again, once per cell that draws them) cost F·48 + K·28 —
// the lists (4 per polygon, 4 per corner), and per frame the projected, clipped polygons (about 24
// per corner) and their depth-sorted tile bins (about 44 per polygon). The faces of all objects
// together are limited to kMaxFaces. A frame that draws faces also holds its drawing threads'
// A-buffers (raster/fragment_buffer.h: up to 2¹⁸ fragments of 32 bytes a band, twice, 16 MiB),
// kFaceBufferBytes each: the pages a frame touches are those its fullest band needs. One-colour
// faces send only the pixels where strokes cross them there (4–9 MiB measured: slices, lit and
// hidden-line scenes); cells and faces of many colours fill the buffers (16–21 MiB measured); the
// model takes 12 MiB, or 64 KiB a drawn face when that is less (a scene of a few faces, such as a
// 5-simplex's 20, fills little: 2 MiB measured). A band row where thousands of faces overlap holds
// more than the band's bound (its fragments are kept whole): the model does not see that depth.
//
// Memory model of a render (RenderMemory, bytes), everything a frame costs:
//   once:                 the meshes, V·8n + E·8, the trail paths, 32 per trail vertex and
//                         dot frame (projection/trail.h traces them once, at the dot frames),
//                         and the motion of the objects and the camera (math/pose_path.h:
//                         about 12 n×n matrices a key, a spline's turn steps counted);
//   per frame in flight:  its geometry, V·(8n + 16) + E·32 (the rest of the mesh model), its
//                         trail dots, 56 each (Trail::most_shown(): trail vertices × the dots one
//                         vertex has within reach), and its framebuffer, 16 bytes a pixel (20 with
//                         the EXR depth plane).
//   before both:          reading the scene file (Scene::read_bytes: the text, its JSON tree, the
//                         description's lists that grow with the file), freed before the render
//                         starts;
//   always:               the program itself, kProgramBytes (code, libraries, allocator arenas,
//                         thread stacks: the peak resident size of a 16×16 render of a 5-simplex,
//                         14.2–14.9 MiB on Debian 12).
// The estimate of the peak (SceneCost::bytes, what `check` prints) is the program plus the larger
// of the reading and the render; the test CostModelCorpus holds it within 1.5× of the measured
// peak resident size of `render --frames 0-0 --threads 1` over a corpus of scenes.
// Once + one frame must fit kMaxSceneBytes, or the render is refused; more frames are drawn at
// once only while they fit (frames_in_flight_that_fit), so `--threads` never multiplies the
// framebuffers past the limit. The 1 024 trail vertices of a 10-cube over 100 000 frames need
// about 5.3 GiB of dots in a late frame, and are refused; an 8192×8192 frame (1 GiB) is drawn one
// at a time.

// Time model (SceneCost::frame_seconds, one core's time for the frame that costs most): a rough
// upper estimate, for the warning that a frame will take long (slow_frame_warning), not a
// promise. Per edge kEdgeSeconds, per dot (vertices drawn as dots, trail dots) kDotSeconds, per
// face kFacePixelSeconds × the frame's pixels (a face covers a few percent of the frame, composited
// at about 10 ns a fragment), per pixel kPixelSeconds (clearing, converting, encoding). Measured on
// this project's machine, one thread: the 16-cube (524 288 edges) at 640×480 in 0.58 s, the
// 9-cube's 4 608 faces at 640×480 in 1.05 s, 10⁶ points from a CSV file in 1.9 s, all including the
// start; the 120-cell's cells, the 20-cube (3.4 s measured, 10.5 estimated) are overestimated, not
// under.

#include <ndrender/core/image_limits.h>
#include <ndrender/core/number_text.h>
#include <ndrender/geometry/mesh_limits.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/geometry/wire_mesh.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace ndr {

struct Scene;

inline constexpr int kMinDim = 2;
inline constexpr int kMaxDim = 64;
inline constexpr int kMaxFrames = 1'000'000;
inline constexpr double kMaxFaces = 10'000'000;  // polygons drawn, all objects together

// The bytes of the memory model per unit.
inline constexpr double kTrailPathBytes = 32;  // one PixelVertex per trail vertex and dot frame
inline constexpr double kTrailDotBytes = 56;   // a TrailDot and its tile-bin entries
inline constexpr double kPixelBytes = 16;      // float RGBA
inline constexpr double kDepthPixelBytes = 4;  // the EXR Z channel's plane
inline constexpr double kFaceListBytes = 4, kFaceCornerListBytes = 4;      // once
inline constexpr double kFaceFrameBytes = 44, kFaceCornerFrameBytes = 24;  // per frame
inline constexpr double kFaceBufferBytes = 12.0 * (1 << 20);               // per frame
inline constexpr double kFaceBufferFaceBytes = 64.0 * (1 << 10);  // … at most, a drawn face
inline constexpr double kEdgeSeconds = 1e-6, kDotSeconds = 2e-6;
inline constexpr double kFacePixelSeconds = 7e-10, kPixelSeconds = 2e-8;
inline constexpr double kSlowFrameSeconds = 30;            // slow_frame_warning's threshold
inline constexpr double kProgramBytes = 14.5 * (1 << 20);  // always

// The polygons a mesh's faces and cells make the renderer draw, and their corners: the faces
// (when `faces`), and every cell's faces again (when `cells`, the faces then counted at the
// average corner count).
struct DrawnPolygons {
  double polygons = 0, corners = 0;
};
DrawnPolygons drawn_polygons(const FaceSize& size, bool faces, bool cells);
// What a built mesh draws when its object has face_opacity > 0: its faces (a drawn cell's faces
// are faces of the mesh); the cells' indices are counted as corners (their memory).
DrawnPolygons drawn_polygons(const WireMesh& mesh);
double estimated_face_bytes(const DrawnPolygons& drawn);
// Empty when `drawn` (with `so_far`, the polygons of the objects before) fits kMaxFaces and,
// with the mesh's own bytes, kMaxSceneBytes; else "<count> faces (about <bytes>); the limit is …".
std::string face_size_problem(const DrawnPolygons& drawn, double so_far, double mesh_bytes);

struct RenderMemory {
  // Before the render, and always.
  double reading = 0, program = kProgramBytes;
  // Once per render.
  double meshes = 0, trail_paths = 0, motion = 0;
  // Per frame in flight.
  double geometry = 0, trail_dots = 0, framebuffer = 0;

  double once() const { return meshes + trail_paths + motion; }
  double per_frame() const { return geometry + trail_dots + framebuffer; }
  double total(int frames_in_flight) const { return once() + frames_in_flight * per_frame(); }
  // The process's peak: the program, and the reading or the render, whichever is larger.
  double peak(int frames_in_flight) const {
    return program + std::max(reading, total(frames_in_flight));
  }
};

struct SceneCost {
  double vertices = 0, edges = 0;
  double faces = 0;              // polygons a frame draws (objects with face_opacity > 0)
  double trail_dots = 0;         // the most dots one frame draws (all trails)
  double trail_path_points = 0;  // trail vertices × dot frames, traced once
  double edge_draws = 0;         // edges × frames, for the whole animation
  double dots = 0;               // vertices drawn as dots in a frame (all objects)
  double frame_seconds = 0;      // one core's time for the costliest frame (time model above)
  RenderMemory memory;           // with a depth plane when asked for
  double bytes = 0;              // memory.peak(1): a render that draws one frame at a time
};
SceneCost estimate_cost(const Scene& scene, bool depth_plane = false);

// When one frame is estimated at more than kSlowFrameSeconds of one core's time: "<scene>: one
// frame is estimated at about 45 s of one core's time (…); expected …", else empty.
std::string slow_frame_warning(const Scene& scene);

// How many frames a render may draw at once within kMaxSceneBytes (≥ 1). Throws InputError,
// naming the scene file, what is too large and the limit, when not even one frame fits.
int frames_in_flight_that_fit(const Scene& scene, bool depth_plane);

}  // namespace ndr
