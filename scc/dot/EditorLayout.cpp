#include "scc/dot/EditorLayout.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace scc::dot {

namespace {

constexpr double kDefaultWidth = 800;  // a state's size when its file has none (the editor's)
constexpr double kDefaultHeight = 600;
constexpr double kFontSize = 14;
constexpr double kMinFontSize = 6;
constexpr double kEndStateShare = 0.5;  // an end state: a circle of half its square
constexpr double kStartOffset = 0.2;    // the start point: this share of the square to the left

// Where a level's coordinates go: the editor's frame (y downward) of the top state.
struct Frame {
  double x0 = 0;
  double y0 = 0;
  double scale = 1;
};

struct Square {
  double left = 0;
  double top = 0;
  double size = 0;
};

std::optional<Square> squareOf(const model::Substate& sub) {
  auto left = layoutNumber(sub.layout.left);
  auto top = layoutNumber(sub.layout.top);
  auto size = layoutNumber(sub.layout.boundingSquareSize);
  if (!left || !top || !size || *size <= 0) return std::nullopt;
  return Square{*left, *top, *size};
}

double dimension(const std::string& text, double fallback) {
  auto v = layoutNumber(text);
  return v && *v > 0 ? *v : fallback;
}

// The size of a state's box before scaling: its width and height (the editor's defaults when
// it has none, or when it is not known: a dynamic remote state, an unresolved one).
std::pair<double, double> stateSize(const model::State* state) {
  if (state == nullptr) return {kDefaultWidth, kDefaultHeight};
  return {dimension(state->width, kDefaultWidth), dimension(state->height, kDefaultHeight)};
}

class LayOut {
 public:
  explicit LayOut(double height) : height_(height) {}

  void level(const ChartLevel& level, const Frame& frame, EditorGeometry& out) {
    out.scales[&level] = frame.scale;
    double font = std::max(kMinFontSize, kFontSize * frame.scale);
    for (const ChartNode& node : level.nodes) {
      auto sq = squareOf(*node.substate);
      if (!sq) continue;
      NodeBox box;
      box.fontSize = font;
      double left = 0, top = 0, w = 0, h = 0;  // the box in the level's coordinates
      if (node.substate->isEnd()) {
        w = h = sq->size * kEndStateShare;
      } else {
        auto [sw, sh] = stateSize(node.state);
        double k = sq->size / std::max(sw, sh);
        w = sw * k;
        h = sh * k;
      }
      left = sq->left + (sq->size - w) / 2;
      top = sq->top + (sq->size - h) / 2;
      box.width = w * frame.scale;
      box.height = h * frame.scale;
      box.centre = flip(frame, left + w / 2, top + h / 2);
      out.nodes[node.id] = box;
      if (node.nested) {
        double k = w / stateSize(node.state).first;
        Frame inner{frame.x0 + left * frame.scale, frame.y0 + top * frame.scale, frame.scale * k};
        this->level(*node.nested, inner, out);
      }
    }
    const model::State& state = *level.state;
    if (state.startState && !level.startId.empty()) {
      auto points = supportPoints(state.startState->supportPoints, frame);
      if (!points.empty()) {
        out.starts[level.startId] = points.front();
      } else if (const ChartNode* first = level.find(state.startState->substateName)) {
        if (auto sq = squareOf(*first->substate)) {
          out.starts[level.startId] =
              flip(frame, sq->left - sq->size * kStartOffset, sq->top + sq->size / 2);
        }
      }
    }
    for (std::size_t i = 0; i < state.transitions.size(); ++i) {
      auto points = supportPoints(state.transitions[i].supportPoints, frame);
      if (!points.empty()) out.supportPoints[{&level, i}] = std::move(points);
    }
  }

 private:
  [[nodiscard]] Point flip(const Frame& frame, double x, double y) const {
    return Point{frame.x0 + x * frame.scale, height_ - (frame.y0 + y * frame.scale)};
  }

  // All of them, or none when one is not a number.
  [[nodiscard]] std::vector<Point> supportPoints(const model::SupportPoints& sp,
                                                 const Frame& frame) const {
    std::vector<Point> out;
    for (const model::SupportPoint& p : sp.points) {
      auto x = layoutNumber(p.posX);
      auto y = layoutNumber(p.posY);
      if (!x || !y) return {};
      out.push_back(flip(frame, *x, *y));
    }
    return out;
  }

  double height_;
};

std::string missingIn(const ChartLevel& level) {
  for (const ChartNode& node : level.nodes) {
    if (!squareOf(*node.substate))
      return "'" + node.substate->name + "' in state '" + level.state->name + "'";
    if (node.nested) {
      std::string inner = missingIn(*node.nested);
      if (!inner.empty()) return inner;
    }
  }
  return {};
}

}  // namespace

std::optional<double> layoutNumber(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string missingEditorLayout(const ChartLevel& top) {
  return missingIn(top);
}

EditorGeometry layOutAsEditor(const ChartLevel& top) {
  // The frame is the top state's size, grown to hold every substate's square.
  auto [width, height] = stateSize(top.state);
  for (const ChartNode& node : top.nodes) {
    if (auto sq = squareOf(*node.substate)) {
      width = std::max(width, sq->left + sq->size);
      height = std::max(height, sq->top + sq->size);
    }
  }
  EditorGeometry out;
  out.frame.centre = Point{width / 2, height / 2};
  out.frame.width = width;
  out.frame.height = height;
  out.frame.fontSize = kFontSize;
  LayOut(height).level(top, Frame{}, out);
  return out;
}

}  // namespace scc::dot
