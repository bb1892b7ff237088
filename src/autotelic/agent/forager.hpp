#pragma once
// The forager: the drives' hand-coded ceiling (docs/how-to/drives.md), as the tracker is the tracking
// task's. From the camera image alone it turns toward the widest blob of the food's gray in view (the
// nearest), drives forward when that blob is within a few columns of the image's centre, turns in place to
// search (toward the side food was last seen) when none is in view, and backs off after a bump, which it
// infers from the image too: driving forward, the image stayed the same (or went back to the one before:
// pinned at the wall, it may turn to and fro across the food).

#include <string>
#include <vector>

#include "autotelic/agent/controller.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/sim/camera.hpp"

namespace autotelic::agent {

/// The forager's constants (ours).
struct ForagerParams {
  double food_gray = 0.8;        ///< the food's gray level (configs/homeostasis.toml's food)
  double gray_tolerance = 0.04;  ///< a column is food when its gray is within this of food_gray (food_fill)
  int centre_columns = 6;  ///< drive forward when the blob's centre is within this many columns of the centre
  double gain = 4.0;       ///< turn levels per column of the blob's offset from the image's centre
  int search_levels = 4;   ///< levels from stop of the in-place turn while no food is in view
  int backoff_steps = 8;   ///< steps it drives backward (turning as it searches) after a bump
  int stuck_steps = 6;     ///< forward steps in a row with the image unchanged (or back to the one before)
                           ///< that it takes for a bump
  int switch_columns = 2;  ///< another food must be this many columns wider to take over from its target
};

/// The forager's config keys (`forager.*`).
template <class V>
void visit_keys(ForagerParams& f, core::Keys<V>& v) {
  using core::closed, core::open_low;
  v.key("forager.food_gray", f.food_gray, "forager: the gray level of the food it seeks", open_low(0, 1));
  v.key("forager.gray_tolerance", f.gray_tolerance,
        "forager: a column is food when its gray is within this of forager.food_gray times the part of "
        "the column food fills (a whole number of rays); keep it below the gap to any other body's gray",
        closed(0, 1));
  v.key("forager.centre_columns", f.centre_columns,
        "forager: drive forward when the food's centre is within this many columns of the image's centre",
        closed(0, 1024));
  v.key("forager.gain", f.gain, "forager: turn levels per column of the food's offset from the centre",
        closed(0, 100));
  v.key("forager.search_levels", f.search_levels,
        "forager: levels from stop of the in-place turn while no food is in view", closed(1, 4));
  v.key("forager.backoff_steps", f.backoff_steps,
        "forager: steps it drives backward after a bump (0: never backs off)", closed(0, 10000));
  v.key("forager.stuck_steps", f.stuck_steps,
        "forager: forward steps in a row with the camera image unchanged (or back to the one before) that it "
        "takes for a bump",
        closed(1, 10000));
  v.key("forager.switch_columns", f.switch_columns,
        "forager: another food must be this many columns wider to take over from the one it turns to",
        closed(0, 1024));
}

/// Where the camera paints a body in the gray image (sim/camera.hpp): a rectangle of its gray centred on
/// the horizon, pooled in blocks of `rows_per_block` blob rows and `rays_per_column` rays. The horizon lies
/// between image rows `horizon_row - 1` and `horizon_row` when camera_reads_gray (camera.height even).
struct ForagerCamera {
  int width = 40;           ///< image columns
  int height = 10;          ///< image rows
  int rows_per_block = 12;  ///< blob rows pooled into one image row: camera.blob_rows / camera.height
  int rays_per_column = 4;  ///< rays pooled into one image column: camera.rays / camera.width
  int horizon_row = 5;      ///< the image row just below the horizon
};

/// The forager's view of `camera`.
ForagerCamera forager_camera(const sim::CameraParams& camera);

/// True when the forager can read a column's gray from `camera`'s image: the horizon lies on a boundary of
/// two image rows (camera.height even, or one blob row per image row).
bool camera_reads_gray(const sim::CameraParams& camera);

/// The gray of the body column `col` shows, read from the two rows at the horizon: for a body of gray g
/// filling the column, the row below holds g (n + 1) / rows_per_block and the row above g n / rows_per_block
/// until both are full (n blob rows above the horizon), so g is rows_per_block times their difference, or
/// the row below when they are equal. A column the body fills k rays of reads g k / rays_per_column; 0 for
/// an empty one.
double column_gray(const ForagerCamera& cam, const core::Image& s, int col);

/// The part of column `col` food fills: k / rays_per_column when the column's gray is within
/// gray_tolerance of food_gray k / rays_per_column for some k of 1 .. rays_per_column, else 0 (no food, or
/// another gray: the decoy's 1 reads 0.25, 0.5, 0.75 or 1 where food's 0.8 reads 0.2, 0.4, 0.6 or 0.8).
double food_fill(const ForagerParams& params, const ForagerCamera& cam, const core::Image& s, int col);

/// A run of columns that food fills: its columns, how wide it is and where its centre is.
struct FoodBlob {
  int left = 0, right = -1;  ///< its first and last columns
  double width = 0.0;        ///< columns of food: the parts of its columns food fills, summed (0: none)
  double centre = 0.0;       ///< its centre column, each column weighed by the part food fills
  bool found() const { return width > 0.0; }
};

/// The widest run of food columns (the nearest food; of two as wide, the one nearer the centre, then the
/// leftmost).
FoodBlob widest_food(const ForagerParams& params, const ForagerCamera& cam, const core::Image& s);

/// The food to turn to, given the centre column of the last step's (`target_centre`, negative for none):
/// the run nearest that centre, within kTrackColumns of it, unless another is switch_columns wider; else
/// the widest (widest_food). Without the target two foods about as wide would take turns, the robot
/// swinging between them.
FoodBlob target_food(const ForagerParams& params, const ForagerCamera& cam, const core::Image& s,
                     double target_centre);

/// A run this many columns from the last step's target is taken for it: at full turn the image moves about
/// two columns a step (65 degrees/s for 0.1 s, 3 degrees a column).
inline constexpr double kTrackColumns = 4.0;

/// What the forager carries from step to step.
struct ForagerState {
  bool last_seen_left = true;       ///< side of the image where food was last seen
  double target_centre = -1.0;      ///< the centre column of the food it turned to last step (negative: none)
  bool drove_forward = false;       ///< the last step's drive level was forward
  int unchanged_steps = 0;          ///< forward steps in a row after which the image was the same
  int backoff_left = 0;             ///< steps of backing off still to go
  int images_kept = 0;              ///< how many of the last two steps' images are kept (0, 1 or 2)
  std::vector<float> last_image;    ///< the last step's image, sized when made
  std::vector<float> image_before;  ///< the image of the step before it
};

/// A state for images of `cam`'s size.
ForagerState make_forager_state(const ForagerCamera& cam);

/// The turn level (0 fast left .. 8 fast right) for camera image `s`, and the drive level (0 backward ..
/// 8 forward) in `drive_level`. Never allocates.
int forager_level(const ForagerParams& params, const ForagerCamera& cam, ForagerState& state,
                  const core::Image& s, int& drive_level);

/// The forager as a controller (a mobile robot's).
class ForagerController final : public Controller {
 public:
  ForagerController(const ForagerParams& p, const sim::CameraParams& camera)
      : params_(p), cam_(forager_camera(camera)), state_(make_forager_state(cam_)) {}
  void begin_leg() override {}
  int decide(const Percept& in, StepInfo& info) override {
    return forager_level(params_, cam_, state_, in.image, info.drive_level);
  }
  void save(core::ByteWriter& out) const override;
  std::string restore(core::ByteReader& in) override;

 private:
  ForagerParams params_;
  ForagerCamera cam_;
  ForagerState state_;
};

}  // namespace autotelic::agent
