#pragma once
// `--frames N`: the pictures of S_t of a run's first N steps, kept in memory by an observer of the step until
// io/frames.hpp writes them as PNGs. With the camera alone (the paper's) a frame is the camera image; with
// several banks (docs/how-to/senses.md) it is a picture of every bank (bank_picture below).

#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/experiment/observer.hpp"

namespace autotelic::experiment {

/// One bank drawn in a picture of banks: a `width` x `height` block of the picture whose top-left is cell
/// (x, y). A grid bank (the camera, 40 x 10) is drawn as it is; a ring (one row of cells with bearings: the
/// sonar) around the robot, front up and the robot's left on the left: its cells on the edge of a block
/// 4 rows high (two cells each side, the rest front and back) when it has a multiple of 4 cells, at least
/// 8, else as a strip; a row without bearings (the compass) as a strip.
struct BankTile {
  std::string name;   ///< the bank ("camera", "sonar", ...); "error (sonar)" for a piece of the error bank
  int offset = 0;     ///< the bank's first value in the vector drawn (S_t, or P_(t-1) and E_t)
  int cells = 0;      ///< the bank's cells
  int width = 0;      ///< the block's cells across
  int height = 1;     ///< its rows
  int x = 0;          ///< picture column of its left edge
  int y = 0;          ///< picture row of its top edge
  bool ring = false;  ///< drawn around the robot (the block's inside is the robot)
};

/// The banks of one vector (S_t, or P_(t-1) and E_t) laid out side by side as one picture, in the layout's
/// order, one column of gap between them, each centred down the tallest.
struct BankPicture {
  static constexpr int kEmpty = -1;  ///< `source` of a cell outside every bank
  static constexpr int kRobot = -2;  ///< `source` of a cell inside a ring: the robot
  int width = 0;                     ///< cells across
  int height = 0;                    ///< rows
  std::vector<BankTile> tiles;
  std::vector<int> source;  ///< per picture cell (row-major), the index of its value in the vector, or kEmpty
                            ///< or kRobot

  /// The value index drawn at picture cell (col, row), or kEmpty or kRobot.
  int at(int col, int row) const { return source[static_cast<std::size_t>(row) * width + col]; }
  /// The tile of the bank named `name`, or nullptr.
  const BankTile* find(const std::string& name) const {
    for (const BankTile& t : tiles) {
      if (t.name == name) return &t;
    }
    return nullptr;
  }
  /// "camera, sonar": the banks drawn, in order, for labels.
  std::string names() const {
    std::string out;
    for (const BankTile& t : tiles) out += (out.empty() ? "" : ", ") + t.name;
    return out;
  }
};

/// The picture of S_t's banks (`predicted_only` false: every bank, at its S offsets; the error bank drawn
/// as one piece per predicted bank, in that bank's shape) or of P's (`predicted_only` true: the predicted
/// banks at their P offsets, for P_(t-1) and E_t). Empty for an empty layout (the camera alone). A ring's
/// cells are placed by their bearings (cell_bearing_rad), so give the config's layout, not a file's.
BankPicture bank_picture(const core::BankLayout& layout, bool predicted_only);

/// Draws `values` (the vector the picture was made for) into `out` (picture.width x picture.height); cells
/// of no bank (and the robot inside a ring) are 0. Never allocates.
void draw_banks(const BankPicture& picture, std::span<const float> values, core::Image& out);

/// Keeps S_t of the run's steps 1..count (RunState::steps_done), buffers sized when it is made (the camera's
/// width x height) or, with several banks, once at the run's first leg, before any step is kept.
class FrameKeeper final : public Observer {
 public:
  FrameKeeper(int count, int width, int height);
  void on_leg_start(const RunState& state, sim::Leg) override;
  void on_step(const RunState& state, const StepView& view) override;
  /// Frame of step k + 1 (valid once that step ran in this process).
  const std::vector<core::Image>& frames() const { return frames_; }

 private:
  void size_for(const sim::World& world);

  std::vector<core::Image> frames_;
  BankPicture picture_;  ///< S_t's banks; empty: the camera alone, a frame is its image
  bool sized_ = false;
};

}  // namespace autotelic::experiment
