#pragma once
// The developing robot's camera: Stage 1.3's blobfinder (160 rays over a 120 degree lens, the first robot a
// ray meets, one-column gaps bridged, a synthetic blob height from range) pooled into the paper's 40 x 10
// gray image in [0, 1] (docs/model.md, Camera).

#include <array>
#include <span>
#include <vector>

#include "autotelic/core/image.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/core/vec2.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/geometry.hpp"

namespace autotelic::sim {

/// Constant parameters of the camera. Defaults from docs/model.md.
struct CameraParams {
  double fov_deg = 120.0;       ///< lens angle, centred on the heading
  int rays = 160;               ///< blob-image columns, one ray each, cast clockwise from the left edge
  int blob_rows = 120;          ///< blob-image rows
  double robot_height_m = 0.6;  ///< synthetic height of every robot
  double deg_per_row = 1.0;     ///< vertical angle of one blob-image row
  int width = 40;               ///< gray image columns; rays must be a multiple of it
  int height = 10;              ///< gray image rows; blob_rows must be a multiple of it
  double noise_sigma = 0.0;     ///< Gaussian noise added to each gray pixel, then clipped to [0, 1] (0: none)
  double dropout = 0.0;         ///< probability that a gray pixel reads 0 (0: none)
};

/// The camera's config keys (`camera.*`).
template <class V>
void visit_keys(CameraParams& cam, core::Keys<V>& v) {
  using core::closed, core::open, core::open_high, core::open_low;
  v.key("camera.fov_deg", cam.fov_deg, "lens angle, degrees, centred on the heading", open(0, 180));
  v.key("camera.rays", cam.rays, "blobfinder rays (blob-image columns); a multiple of camera.width",
        closed(1, 16384));
  v.key("camera.blob_rows", cam.blob_rows, "blob-image rows; a multiple of camera.height", closed(1, 16384));
  v.key("camera.robot_height_m", cam.robot_height_m, "synthetic robot height for blob rows, m",
        open_low(0, 100));
  v.key("camera.deg_per_row", cam.deg_per_row, "vertical angle of one blob-image row, degrees",
        open_low(0, 90));
  v.key("camera.width", cam.width, "gray image columns (S and P banks are width x height)", closed(1, 1024));
  v.key("camera.height", cam.height, "gray image rows", closed(1, 1024));
  v.key("camera.noise_sigma", cam.noise_sigma,
        "Gaussian noise added to each gray pixel, clipped to [0, 1] (0: none)", closed(0, 1));
  v.key("camera.dropout", cam.dropout, "probability that a gray pixel reads 0 (0: none)", open_high(0, 1));
}

/// Camera noise on the gray image (docs/beyond.md): each pixel gets noise_sigma * N(0, 1) and is clipped to
/// [0, 1], then reads 0 with probability dropout; draws from `rng` (the world stream) only what is switched
/// on.
void add_noise(const CameraParams& params, core::Rng& rng, core::Image& image);

/// One blob: a run of columns of one robot, with its rectangle in the blob image.
struct Blob {
  int body = -1;         ///< index into the bodies passed to render()
  int left = 0;          ///< first column (inclusive)
  int right = 0;         ///< last column (inclusive)
  int top = 0;           ///< first row (inclusive)
  int bottom = 0;        ///< last row (inclusive)
  double range_m = 0.0;  ///< range at the blob's centre column, to the robot's near face
  float gray = 0.0f;
};

/// The most blobs one render finds: two per body (geometry.hpp's kMaxBodies).
inline constexpr int kMaxBlobs = 2 * kMaxBodies;

/// What one render produces; every buffer sized by make_camera_frame.
struct CameraFrame {
  core::Image image;                 ///< the 40 x 10 gray image S
  std::vector<int> column_body;      ///< per ray: index of the first robot it meets, -1 for none
  std::vector<double> column_range;  ///< scratch: range where two robots' spans overlap, m, else 0
  std::vector<float> column_gray;    ///< per column of the blob image: painted gray level (0 background)
  std::vector<int> column_top;       ///< per column: first painted row (-1 when unpainted)
  std::vector<int> column_bottom;    ///< per column: last painted row
  std::vector<core::Vec2> ray_unit;  ///< per column: its ray's direction relative to the heading, (cos, sin)
  /// Scratch: the columns the last render may have written, [dirty_lo, dirty_hi] (empty when dirty_lo >
  /// dirty_hi); every other column holds the empty values (-1, 0).
  int dirty_lo = 0, dirty_hi = -1;
  std::array<Blob, kMaxBlobs> blobs{};
  int blob_count = 0;
  /// Per body of the last render: the bearing of its centre from the heading, (-pi, pi], left positive
  /// (the same value as sim::bearing_rad, computed once here), and whether some ray met it first (a gray-0
  /// body, which no ray meets and nothing shows: whether its span lies in the lens, so that the measures can
  /// say where the robot faced).
  std::array<double, kMaxBodies> bearing_rad{};
  std::array<bool, kMaxBodies> in_view{};
};

/// A frame whose buffers fit `params`.
CameraFrame make_camera_frame(const CameraParams& params);

/// Renders what a camera at `eye` looking along `heading_rad` sees of `bodies` (at most kMaxBodies).
/// Pure: the same inputs give the same frame. Never allocates.
void render(const CameraParams& params, core::Vec2 eye, double heading_rad, std::span<const Body> bodies,
            CameraFrame& out);

/// True when some ray of the last render met body `index` first (any part of it is in view).
bool body_in_view(const CameraFrame& frame, int index);

/// A blob's range and half-height in rows (floor(atan2(robot_height / 2, range) / deg_per_row)) from a
/// box's frame and the unit direction `dir` of its centre column's ray, with an approximate atan: true
/// when they are sure to be those of the exact range and atan2 (the ray runs more than 1e-9 m inside the
/// box and the row count is more than 1e-3 from a whole number); false leaves the exact way to the caller.
/// `height_m`: the body's height (0: robot_height_m, every robot's).
bool quick_blob_rows(const CameraParams& params, const BoxFrame& box, core::Vec2 eye, core::Vec2 dir,
                     double& range_m, int& half_rows, double height_m = 0.0);

}  // namespace autotelic::sim
