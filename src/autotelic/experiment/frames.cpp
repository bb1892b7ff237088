#include "autotelic/experiment/frames.hpp"

#include <algorithm>
#include <numeric>

#include "autotelic/core/check.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace autotelic::experiment {
namespace {

// A bank's tile and, per bank cell, where in the tile's block it is drawn (row-major).
struct Placed {
  BankTile tile;
  std::vector<int> where;
};

// A ring's cells in the order they lie around the robot, unrolled from behind on the left (+180 deg) through
// the left, the front and the right to behind on the right (-180 deg), as the camera's columns run from
// +fov/2 to -fov/2. Cells of equal bearing (the sonar's front and back cells at +-90 deg) keep the bank's
// order on the right and reverse it on the left, so that a bank listing its front cells first (the sonar) is
// drawn in order around the robot.
std::vector<int> unrolled(const core::Bank& bank) {
  std::vector<int> order(static_cast<std::size_t>(bank.size()));
  std::iota(order.begin(), order.end(), 0);
  const auto bearing = [&](int i) { return bank.cell_bearing_rad[static_cast<std::size_t>(i)]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (bearing(a) != bearing(b)) return bearing(a) > bearing(b);
    return bearing(a) >= 0.0 ? a > b : a < b;
  });
  return order;
}

Placed place(const core::Bank& bank, int offset, std::string name) {
  Placed p;
  p.tile.name = std::move(name);
  p.tile.offset = offset;
  p.tile.cells = bank.size();
  p.tile.width = bank.width;
  p.tile.height = bank.height;
  p.where.resize(static_cast<std::size_t>(bank.size()));
  std::iota(p.where.begin(), p.where.end(), 0);
  if (bank.height != 1 || !bank.has_bearings()) return p;
  const std::vector<int> order = unrolled(bank);
  const int n = bank.size();
  if (n < 8 || n % 4 != 0) {
    for (int u = 0; u < n; ++u) p.where[static_cast<std::size_t>(order[static_cast<std::size_t>(u)])] = u;
    return p;
  }
  // Around a block w x 4: from the back row's middle leftward, up the left side, the front row left to
  // right, down the right side, and the back row from the right to its middle.
  const int w = (n - 4) / 2, h = 4;
  std::vector<int> edge;
  for (int x = w / 2 - 1; x >= 0; --x) edge.push_back((h - 1) * w + x);
  for (int y = h - 2; y >= 1; --y) edge.push_back(y * w);
  for (int x = 0; x < w; ++x) edge.push_back(x);
  for (int y = 1; y <= h - 2; ++y) edge.push_back(y * w + w - 1);
  for (int x = w - 1; x >= w / 2; --x) edge.push_back((h - 1) * w + x);
  for (int u = 0; u < n; ++u)
    p.where[static_cast<std::size_t>(order[static_cast<std::size_t>(u)])] = edge[static_cast<std::size_t>(u)];
  p.tile.width = w;
  p.tile.height = h;
  p.tile.ring = true;
  return p;
}

}  // namespace

BankPicture bank_picture(const core::BankLayout& layout, bool predicted_only) {
  std::vector<Placed> placed;
  for (const core::Bank& b : layout.banks) {
    if (predicted_only) {
      if (b.predicted) placed.push_back(place(b, b.p_offset, b.name));
    } else if (sim::source_of(b) != sim::SenseSource::kLastError) {
      placed.push_back(place(b, b.s_offset, b.name));
    } else {
      // E_(t-1) holds the predicted banks in P's order: each piece is drawn in its own bank's shape.
      for (const core::Bank& p : layout.banks) {
        if (p.predicted) placed.push_back(place(p, b.s_offset + p.p_offset, "error (" + p.name + ")"));
      }
    }
  }
  BankPicture pic;
  for (const Placed& p : placed) {
    pic.height = std::max(pic.height, p.tile.height);
    pic.width += (pic.width > 0 ? 1 : 0) + p.tile.width;  // a column of gap before every bank but the first
  }
  pic.source.assign(static_cast<std::size_t>(pic.width) * pic.height, BankPicture::kEmpty);
  int x = 0;
  for (Placed& p : placed) {
    BankTile& t = p.tile;
    t.x = x;
    t.y = (pic.height - t.height) / 2;
    x += t.width + 1;
    if (t.ring) {
      for (int row = t.y + 1; row < t.y + t.height - 1; ++row) {
        for (int col = t.x + 1; col < t.x + t.width - 1; ++col)
          pic.source[static_cast<std::size_t>(row) * pic.width + col] = BankPicture::kRobot;
      }
    }
    for (int i = 0; i < t.cells; ++i) {
      const int in_block = p.where[static_cast<std::size_t>(i)];
      const int col = t.x + in_block % t.width, row = t.y + in_block / t.width;
      pic.source[static_cast<std::size_t>(row) * pic.width + col] = t.offset + i;
    }
    pic.tiles.push_back(std::move(t));
  }
  return pic;
}

void draw_banks(const BankPicture& picture, std::span<const float> values, core::Image& out) {
  AUTOTELIC_ASSERT(out.width == picture.width && out.height == picture.height);
  for (std::size_t c = 0; c < picture.source.size(); ++c) {
    const int at = picture.source[c];
    out.data[c] =
        at >= 0 && static_cast<std::size_t>(at) < values.size() ? values[static_cast<std::size_t>(at)] : 0.0f;
  }
}

FrameKeeper::FrameKeeper(int count, int width, int height) : frames_(count, core::Image(width, height)) {}

void FrameKeeper::size_for(const sim::World& world) {
  sized_ = true;
  if (world.s.empty()) return;  // the camera alone: a frame is its image, as made
  picture_ = bank_picture(world.layout, false);
  for (core::Image& f : frames_) f = core::Image(picture_.width, picture_.height);
}

void FrameKeeper::on_leg_start(const RunState& state, sim::Leg) {
  if (!sized_) size_for(state.world);
}

void FrameKeeper::on_step(const RunState& state, const StepView& view) {
  const long long k = state.steps_done - 1;  // the step being observed (steps_done counts it)
  if (k >= static_cast<long long>(frames_.size())) return;
  if (!sized_) size_for(*view.world);  // a run driven from a restored mid-leg state: once
  if (!picture_.tiles.empty()) {
    draw_banks(picture_, sim::sensed(*view.world), frames_[k]);
    return;
  }
  const std::vector<float>& s = view.world->frame.image.data;
  std::copy(s.begin(), s.end(), frames_[k].data.begin());
}

}  // namespace autotelic::experiment
