#include "scc/dot/DotWriter.h"

#include <algorithm>
#include <charconv>
#include <functional>
#include <vector>

#include "scc/dot/EditorLayout.h"
#include "scc/json/ValueCodec.h"

namespace scc::dot {

namespace {

constexpr double kPointsPerInch = 72;
// The editor layout's edges and start dots at the top level, and the least they shrink to.
constexpr double kEdgeFont = 10;
constexpr double kMinEdgeFont = 5;
constexpr double kMinArrowSize = 0.3;
constexpr double kStartSize = 0.12;  // inches
constexpr double kMinStartSize = 0.04;
constexpr double kMinFont = 5;
constexpr double kLineHeight = 1.2;  // of a label's line, in font sizes
constexpr double kTitleGap = 0.3;    // between a box's top and its title, in font sizes

// A coordinate or size for Graphviz: at most 4 decimals, no trailing zeros.
std::string number(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 4);
  if (ec != std::errc()) return "0";
  std::string s(buf, end);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0')
      s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i != 0) out += '\n';
    out += lines[i];
  }
  return out;
}

std::string joinNames(const std::vector<model::Parameter>& params) {
  std::string out;
  for (const model::Parameter& p : params) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

void addParameterLines(std::vector<std::string>& lines, const model::State* state) {
  if (state == nullptr) return;
  if (!state->inputs.empty()) lines.push_back("in: " + joinNames(state->inputs));
  if (!state->outputs.empty()) lines.push_back("out: " + joinNames(state->outputs));
}

// A Value mapping's value in the plain form (5, "text", {"x":1,...}) when it decodes as the
// target's type, else as written.
std::string valueText(const model::ParameterMapping& m, const model::Type& type) {
  std::string raw = m.value ? *m.value : m.from;
  if (type.valid()) {
    if (auto v = json::parseAnyValue(raw, type)) return json::encodePlainValue(*v);
  }
  return raw;
}

// The type of the parameter a mapping fills: an input of the substate entered (a dynamic remote
// state's proxyName and stateName are strings), or a local or output of the state drawn.
using TargetType = std::function<model::Type(const std::string&)>;

TargetType inputOf(const ChartNode* node) {
  return [node](const std::string& name) {
    if (node == nullptr) return model::Type{};
    if (node->substate->kind == model::SubstateKind::DynamicRemote) {
      return name == "proxyName" || name == "stateName"
                 ? model::Type::single(model::TypeKind::String)
                 : model::Type{};
    }
    const model::Parameter* p = node->state != nullptr
                                    ? node->state->findParameter(model::ParameterKind::Input, name)
                                    : nullptr;
    return p != nullptr ? p->parsedType() : model::Type{};
  };
}

TargetType parameterOf(const model::State& state, model::ParameterKind kind) {
  return [&state, kind](const std::string& name) {
    const model::Parameter* p = state.findParameter(kind, name);
    return p != nullptr ? p->parsedType() : model::Type{};
  };
}

// "from -> to" of one mapping: the source as its type reads it (a Value's value, an event's
// parameter, a data field), the target marked when it is the parent's local or output.
std::string mappingLine(const model::ParameterMapping& m, std::string_view target,
                        const TargetType& typeOf) {
  std::string source;
  switch (m.sourceType()) {
    case model::SourceType::Value:
      source = valueText(m, typeOf(m.to));
      break;
    case model::SourceType::Event:
      source = "event." + m.from;
      break;
    case model::SourceType::DataField:
      source = "datafield " + m.from;
      break;
    default:
      source = m.from;
      break;
  }
  std::string line = source + " -> " + m.to;
  if (!target.empty()) line += " (" + std::string(target) + ")";
  if (m.convert) line += " [" + *m.convert + "]";
  return line;
}

void addMappingLines(std::vector<std::string>& lines, const model::ParameterMappingList& list,
                     std::string_view target, const TargetType& typeOf) {
  for (const model::ParameterMapping& m : list)
    lines.push_back(mappingLine(m, target, typeOf));
}

std::string commentText(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

class Writer {
 public:
  Writer(const ChartTree& tree, const DotOptions& options)
      : tree_(tree), options_(options), ids_(tree.ids) {}

  std::string write() {
    const model::State& top = *tree_.top.state;
    bool editor = options_.layout == Layout::Editor;
    out_ += "// scc dot: state '" + commentText(top.name) + "' of group '" +
            commentText(tree_.group->name) +
            "'; render with: " + (editor ? "neato -n -Tsvg" : "dot -Tsvg") + "\n";
    out_ += "digraph " + dotQuoted(top.name) + " {\n";
    if (editor) {
      geometry_ = layOutAsEditor(tree_.top);
      out_ +=
          "  graph [splines=curved, outputorder=nodesfirst, fontname=\"Helvetica\", "
          "pad=0.2];\n";
      out_ +=
          "  node [shape=box, style=\"rounded,filled\", fillcolor=white, fixedsize=shape, "
          "fontname=\"Helvetica\"];\n";
      out_ += "  edge [fontname=\"Helvetica\", fontsize=10];\n";
      writeEditor();
    } else {
      out_ +=
          "  graph [rankdir=LR, compound=true, fontname=\"Helvetica\", fontsize=12, "
          "labeljust=l];\n";
      out_ += "  node [shape=box, style=rounded, fontname=\"Helvetica\", fontsize=11];\n";
      out_ += "  edge [fontname=\"Helvetica\", fontsize=10];\n";
      if (tree_.top.nodes.empty()) {
        out_ += "  " + dotQuoted(tree_.top.clusterId) + " [label=" + dotQuoted(topLabel()) + "];\n";
      } else {
        writeCluster(tree_.top, topLabel(), 1);
      }
    }
    out_ += "}\n";
    return out_;
  }

 private:
  // --- labels -------------------------------------------------------------------------------

  [[nodiscard]] std::string topLabel() const {
    std::vector<std::string> lines{tree_.top.state->name};
    if (options_.params) addParameterLines(lines, tree_.top.state);
    return joinLines(lines);
  }

  [[nodiscard]] std::string nodeLabel(const ChartNode& node) const {
    const model::Substate& sub = *node.substate;
    std::string first = sub.name;
    if (node.state != nullptr && node.state->name != sub.name) first += " : " + node.state->name;
    std::vector<std::string> lines{first};
    switch (sub.kind) {
      case model::SubstateKind::End:
        if (sub.event != sub.name) lines.push_back(sub.event);
        break;
      case model::SubstateKind::Remote:
        lines.push_back(node.groupName);
        break;
      case model::SubstateKind::DynamicRemote:
        lines.emplace_back("(dynamic remote state)");
        break;
      case model::SubstateKind::Local:
        if (node.state == nullptr) lines.emplace_back("(not found)");
        break;
    }
    if (!node.note.empty()) lines.push_back("(" + node.note + ")");
    if (options_.params) addParameterLines(lines, node.state);
    return joinLines(lines);
  }

  [[nodiscard]] std::string transitionLabel(const ChartLevel& level, const model::Transition& t,
                                            const ChartNode* to) const {
    std::vector<std::string> lines{t.eventName};
    if (options_.params) {
      addMappingLines(lines, t.mappings, "", inputOf(to));
      addMappingLines(lines, t.toParentsLocal, "local",
                      parameterOf(*level.state, model::ParameterKind::Local));
      addMappingLines(lines, t.toParentsOutput, "output",
                      parameterOf(*level.state, model::ParameterKind::Output));
    }
    return joinLines(lines);
  }

  [[nodiscard]] std::string startLabel(const model::StartState& s, const ChartNode* to) const {
    std::vector<std::string> lines;
    if (options_.params) addMappingLines(lines, s.mappings, "", inputOf(to));
    return joinLines(lines);
  }

  // The look of a node by kind, as attributes after its label.
  [[nodiscard]] static std::string kindAttributes(const ChartNode& node, bool editor) {
    std::string filled = editor ? ",filled" : "";
    switch (node.substate->kind) {
      case model::SubstateKind::End:
        return editor ? ", shape=doublecircle, style=filled"
                      : ", shape=doublecircle, style=solid, fontsize=10";
      case model::SubstateKind::Remote:
      case model::SubstateKind::DynamicRemote:
        return ", style=\"rounded,dashed" + filled + "\"";
      case model::SubstateKind::Local:
        if (node.state == nullptr) return ", style=\"rounded,dotted" + filled + "\"";
        if (!node.note.empty()) return ", style=\"rounded,bold" + filled + "\"";
        return "";
    }
    return "";
  }

  // --- Graphviz layout: nested states are clusters ----------------------------------------

  // The node an edge to or from `node` attaches to: a nested state's start point (or its first
  // substate), clipped to the cluster by lhead/ltail.
  static const std::string& anchor(const ChartNode& node) {
    if (!node.nested) return node.id;
    const ChartLevel& level = *node.nested;
    if (!level.startId.empty()) return level.startId;
    return anchor(level.nodes.front());
  }

  void writeCluster(const ChartLevel& level, const std::string& title, int indent) {
    std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    out_ += pad + "subgraph " + dotQuoted(level.clusterId) + " {\n";
    out_ += pad + "  label=" + dotQuoted(title) + ";\n";
    out_ += pad + "  style=rounded;\n";
    const model::State& state = *level.state;
    if (!level.startId.empty())
      out_ += pad + "  " + dotQuoted(level.startId) + " [shape=point, width=0.12];\n";
    for (const ChartNode& node : level.nodes) {
      if (node.nested) {
        writeCluster(*node.nested, nodeLabel(node), indent + 1);
      } else {
        out_ += pad + "  " + dotQuoted(node.id) + " [label=" + dotQuoted(nodeLabel(node)) +
                kindAttributes(node, false) + "];\n";
      }
    }
    if (!level.startId.empty()) {
      if (const ChartNode* to = level.find(state.startState->substateName)) {
        std::string attrs;
        std::string label = startLabel(*state.startState, to);
        if (!label.empty()) attrs += "label=" + dotQuoted(label);
        if (to->nested) {
          if (!attrs.empty()) attrs += ", ";
          attrs += "lhead=" + dotQuoted(to->nested->clusterId);
        }
        out_ += pad + "  " + dotQuoted(level.startId) + " -> " + dotQuoted(anchor(*to)) +
                (attrs.empty() ? "" : " [" + attrs + "]") + ";\n";
      }
    }
    for (const model::Transition& t : state.transitions) {
      const ChartNode* from = level.find(t.from);
      const ChartNode* to = level.find(t.to);
      if (from == nullptr || to == nullptr) continue;
      std::string attrs = "label=" + dotQuoted(transitionLabel(level, t, to));
      // A loop on a cluster has no lhead/ltail: the cluster would be inside itself.
      if (from != to) {
        if (from->nested) attrs += ", ltail=" + dotQuoted(from->nested->clusterId);
        if (to->nested) attrs += ", lhead=" + dotQuoted(to->nested->clusterId);
      }
      out_ += pad + "  " + dotQuoted(anchor(*from)) + " -> " + dotQuoted(anchor(*to)) + " [" +
              attrs + "];\n";
    }
    out_ += pad + "}\n";
  }

  // --- editor layout: every node has its pos; nested states are boxes with their substates
  // inside (neato -n draws no clusters) ------------------------------------------------------

  [[nodiscard]] static std::string placed(const NodeBox& box, bool withSize) {
    std::string s = ", pos=\"" + number(box.centre.x) + "," + number(box.centre.y) + "!\"";
    if (withSize) {
      s += ", width=" + number(box.width / kPointsPerInch) +
           ", height=" + number(box.height / kPointsPerInch);
    }
    return s + ", fontsize=" + number(box.fontSize);
  }

  // The box's font, smaller where the label would be wider than the box (or the circle's
  // inner square), down to kMinFont: Helvetica's letters are about 0.55 of the font size wide.
  [[nodiscard]] static double fittingFont(const std::string& label, const NodeBox& box,
                                          bool circle) {
    std::size_t longest = 0, line = 0;
    for (char c : label) {
      bool continuation = (static_cast<unsigned char>(c) & 0xC0) == 0x80;  // UTF-8
      line = c == '\n' ? 0 : line + (continuation ? 0 : 1);
      longest = std::max(longest, line);
    }
    double room = (circle ? box.width * 0.7 : box.width) * 0.9;
    double fit = longest == 0 ? box.fontSize : room / (static_cast<double>(longest) * 0.55);
    return std::max(kMinFont, std::min(box.fontSize, fit));
  }

  [[nodiscard]] static std::string pointAt(const Point& p) {
    return ", pos=\"" + number(p.x) + "," + number(p.y) + "!\"";
  }

  [[nodiscard]] double scaleOf(const ChartLevel& level) const {
    auto it = geometry_.scales.find(&level);
    return it != geometry_.scales.end() ? it->second : 1.0;
  }

  // The edges of a nested level are drawn smaller, as its states are: font and arrowheads.
  [[nodiscard]] std::string edgeFont(const ChartLevel& level) const {
    return "fontsize=" + number(std::max(kMinEdgeFont, kEdgeFont * scaleOf(level)));
  }
  // " [a, b]" of the attributes given and, on a nested level, the smaller look; or "".
  [[nodiscard]] std::string edgeAttributes(const ChartLevel& level,
                                           std::vector<std::string> attrs) const {
    double scale = scaleOf(level);
    if (scale < 1) {
      attrs.push_back(edgeFont(level));
      attrs.push_back("arrowsize=" + number(std::max(kMinArrowSize, scale)));
    }
    if (attrs.empty()) return "";
    std::string s = " [";
    for (std::size_t i = 0; i < attrs.size(); ++i)
      s += (i == 0 ? "" : ", ") + attrs[i];
    return s + "]";
  }

  void writeEditorNodes(const ChartLevel& level) {
    for (const ChartNode& node : level.nodes) {
      auto it = geometry_.nodes.find(node.id);
      if (it == geometry_.nodes.end()) continue;
      NodeBox box = it->second;
      std::string label = nodeLabel(node);
      box.fontSize = fittingFont(label, box, node.substate->isEnd());
      if (node.nested) {
        out_ += "  " + dotQuoted(node.id) + " [label=\"\"" + kindAttributes(node, true) +
                placed(box, true) + "];\n";
        writeTitle(node.id, label, box);
        writeEditorNodes(*node.nested);
      } else {
        out_ += "  " + dotQuoted(node.id) + " [label=" + dotQuoted(label) +
                kindAttributes(node, true) + placed(box, true) + "];\n";
      }
    }
    auto start = geometry_.starts.find(level.startId);
    if (start != geometry_.starts.end()) {
      std::string size = number(std::max(kMinStartSize, kStartSize * scaleOf(level)));
      out_ += "  " + dotQuoted(level.startId) + " [shape=point, style=filled, fillcolor=black, " +
              "width=" + size + ", height=" + size + pointAt(start->second) + "];\n";
    }
  }

  void writeEditorEdges(const ChartLevel& level) {
    const model::State& state = *level.state;
    if (geometry_.starts.contains(level.startId)) {
      const ChartNode* to = level.find(state.startState->substateName);
      if (to != nullptr && geometry_.nodes.contains(to->id)) {
        std::string label = startLabel(*state.startState, to);
        std::vector<std::string> attrs;
        if (!label.empty()) attrs.push_back("label=" + dotQuoted(label));
        out_ += "  " + dotQuoted(level.startId) + " -> " + dotQuoted(to->id) +
                edgeAttributes(level, attrs) + ";\n";
      }
    }
    for (std::size_t i = 0; i < state.transitions.size(); ++i) {
      const model::Transition& t = state.transitions[i];
      const ChartNode* from = level.find(t.from);
      const ChartNode* to = level.find(t.to);
      if (from == nullptr || to == nullptr || !geometry_.nodes.contains(from->id) ||
          !geometry_.nodes.contains(to->id))
        continue;
      std::string label = dotQuoted(transitionLabel(level, t, to));
      auto points = geometry_.supportPoints.find({&level, i});
      if (points == geometry_.supportPoints.end()) {
        out_ += "  " + dotQuoted(from->id) + " -> " + dotQuoted(to->id) +
                edgeAttributes(level, {"label=" + label}) + ";\n";
        continue;
      }
      // Through the support points: the middle one carries the label (where the editor puts
      // it), the others are invisible bends; only the last piece has an arrowhead.
      const std::vector<Point>& via = points->second;
      std::vector<std::string> chain{from->id};
      for (std::size_t k = 0; k < via.size(); ++k) {
        std::string id = ids_.take("(via)");
        if (k == via.size() / 2) {
          out_ += "  " + dotQuoted(id) + " [shape=plaintext, style=filled, fixedsize=false, " +
                  "width=0, height=0, margin=0.02, label=" + label + pointAt(via[k]) + ", " +
                  edgeFont(level) + "];\n";
        } else {
          out_ += "  " + dotQuoted(id) + " [shape=point, style=invis, width=0.01, height=0.01" +
                  pointAt(via[k]) + "];\n";
        }
        chain.push_back(id);
      }
      chain.push_back(to->id);
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        out_ +=
            "  " + dotQuoted(chain[k]) + " -> " + dotQuoted(chain[k + 1]) +
            edgeAttributes(level, k + 2 < chain.size() ? std::vector<std::string>{"arrowhead=none"}
                                                       : std::vector<std::string>{}) +
            ";\n";
      }
    }
    for (const ChartNode& node : level.nodes) {
      if (node.nested) writeEditorEdges(*node.nested);
    }
  }

  // The name of a state drawn with its substates inside, at the top of its box: a node of its
  // own, since a label that does not fit a node of fixed size is a warning of Graphviz.
  void writeTitle(const std::string& of, const std::string& title, const NodeBox& box) {
    double lines = 1;
    for (char c : title)
      lines += c == '\n' ? 1 : 0;
    double half = lines * box.fontSize * kLineHeight / 2;
    Point at{box.centre.x, box.centre.y + box.height / 2 - half - box.fontSize * kTitleGap};
    out_ += "  " + dotQuoted(ids_.take(of + " (title)")) +
            " [shape=plaintext, style=solid, fixedsize=false, width=0, height=0, margin=0, " +
            "label=" + dotQuoted(title) + pointAt(at) + ", fontsize=" + number(box.fontSize) +
            "];\n";
  }

  void writeEditor() {
    out_ += "  " + dotQuoted(tree_.top.clusterId) + " [label=\"\", style=rounded" +
            placed(geometry_.frame, true) + "];\n";
    writeTitle(tree_.top.clusterId, topLabel(), geometry_.frame);
    writeEditorNodes(tree_.top);
    writeEditorEdges(tree_.top);
  }

  const ChartTree& tree_;
  const DotOptions& options_;
  IdAllocator ids_;
  EditorGeometry geometry_;
  std::string out_;
};

}  // namespace

std::string dotQuoted(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\r':
        if (i + 1 < text.size() && text[i + 1] == '\n') break;  // \r\n: one line break
        out += "\\n";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string writeDot(const ChartTree& tree, const DotOptions& options) {
  return Writer(tree, options).write();
}

}  // namespace scc::dot
