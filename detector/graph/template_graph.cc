#include "detector/graph/template_graph.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "detector/graph/target_describer.h"
#include "sim/check.h"
#include "sim/files.h"
#include "sim/yaml_fields.h"

namespace seeksim::detector::graph {

int TargetTemplates::node_index(const std::string& id) const {
  for (size_t i = 0; i < node_ids.size(); ++i) {
    if (node_ids[i] == id) return static_cast<int>(i);
  }
  return -1;
}

std::string ShippedTemplatePath(const std::string& name) {
  return std::string(SEEKSIM_TEMPLATES_DIR) + "/" + name + ".yaml";
}

std::vector<std::string> ShippedTargets() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(SEEKSIM_TEMPLATES_DIR)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string TemplatePath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) return name_or_path;
  const std::string shipped = ShippedTemplatePath(name_or_path);
  if (std::filesystem::is_regular_file(shipped)) return shipped;
  std::ostringstream known;
  for (const std::string& n : ShippedTargets()) known << (known.tellp() ? ", " : "") << n;
  SEEKSIM_THROW("unknown target '" << name_or_path << "' (shipped: " << known.str() << "; or give a template file path)");
}

TargetTemplates TargetTemplates::Load(const std::string& path) {
  return Parse(sim::ReadTextFile(path, "template file"), path);
}

namespace {

// A node id named in a list: it must be one of the file's nodes.
int NodeNamed(const TargetTemplates& t, const YAML::Node& n, const std::string& what) {
  SEEKSIM_THROW_UNLESS(n.IsScalar(), what << " must be a node id");
  const int i = t.node_index(n.Scalar());
  if (i >= 0) return i;
  std::ostringstream known;
  for (const std::string& id : t.node_ids) known << (known.tellp() ? ", " : "") << id;
  SEEKSIM_THROW(what << " names unknown node '" << n.Scalar() << "' (nodes: " << known.str() << ")");
}

// [a, b] of two different nodes.
std::pair<int, int> NodePair(const TargetTemplates& t, const YAML::Node& pair, const std::string& what) {
  SEEKSIM_THROW_UNLESS(pair.IsSequence() && pair.size() == 2, what << " must be [a, b]");
  const int a = NodeNamed(t, pair[0], what), b = NodeNamed(t, pair[1], what);
  SEEKSIM_THROW_UNLESS(a != b, what << " = [" << t.node_ids[a] << ", " << t.node_ids[b] << "] joins a node to itself");
  return {a, b};
}

const YAML::Node ConstraintList(const YAML::Node& map, const std::string& where) {
  const YAML::Node list = map["constraints"];
  SEEKSIM_THROW_UNLESS(list && list.IsSequence(), where << ": field 'constraints' must be a list");
  return list;
}

}  // namespace

TargetTemplates TargetTemplates::Parse(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(source << ": not valid YAML (line " << e.mark.line + 1 << "): " << e.msg);
  }
  TargetTemplates t;
  try {
    yaml::CheckKeys(root, {"target", "describer", "placer", "paper", "nodes", "edges", "templates"}, source);
    t.target = yaml::String(root, "target", source);
    t.describer = yaml::StringOr(root, "describer", t.describer, source);
    try {
      FindTargetDescriber(t.describer);
    } catch (const Error& e) {
      SEEKSIM_THROW(source << ": field 'describer' = '" << t.describer << "': " << e.what());
    }
    t.placer = yaml::StringOr(root, "placer", "", source);
    if (const YAML::Node p = root["paper"]) {
      const std::string at = source + ": paper";
      yaml::CheckKeys(p, {"name", "table3_ms", "table3_greedy_runs"}, at);
      TargetTemplates::PaperFigures paper;
      paper.name = yaml::String(p, "name", at);
      paper.table3_ms = yaml::Numbers(p, "table3_ms", 0, 1e6, at);
      SEEKSIM_THROW_UNLESS(paper.table3_ms.empty() || paper.table3_ms.size() == 4,
                           at << ": field 'table3_ms' must be [random, sampling, algorithm2, optimal]");
      paper.table3_greedy_runs = yaml::IntegerOr(p, "table3_greedy_runs", 0, 0, 1000000, at);
      t.paper = paper;
    }
    const YAML::Node nodes = root["nodes"];
    SEEKSIM_THROW_UNLESS(nodes && nodes.IsMap() && nodes.size() > 0, source << ": field 'nodes' must be a non-empty map of node ids");
    for (const auto& kv : nodes) {
      SEEKSIM_THROW_UNLESS(kv.first.IsScalar() && !kv.first.Scalar().empty(), source << ": field 'nodes' has a key that is not a node id");
      const std::string id = kv.first.Scalar();
      SEEKSIM_THROW_UNLESS(t.node_index(id) < 0, source << ": field 'nodes." << id << "' appears twice");
      t.node_ids.push_back(id);
      const std::string at = source + ": nodes." + id;
      yaml::CheckKeys(kv.second, {"constraints"}, at);
      const YAML::Node list = ConstraintList(kv.second, at);
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string where = at + ".constraints[" + std::to_string(i) + "]";
        TemplateConstraint c;
        c.constraint = MakeConstraint(list[i], where);
        SEEKSIM_THROW_UNLESS(c.constraint->kind() == Constraint::Kind::kNode,
                             where << ": '" << c.constraint->type() << "' is an edge constraint; put it under 'edges'");
        c.node = static_cast<int>(t.node_ids.size()) - 1;
        c.name = c.constraint->type() + "(" + id + ")";
        t.constraints.push_back(std::move(c));
      }
    }
    std::vector<std::pair<int, int>> constrained_pairs;
    if (root["edges"]) {
      SEEKSIM_THROW_UNLESS(root["edges"].IsSequence(), source << ": field 'edges' must be a list");
      for (size_t e = 0; e < root["edges"].size(); ++e) {
        const YAML::Node edge = root["edges"][e];
        const std::string at = source + ": edges[" + std::to_string(e) + "]";
        yaml::CheckKeys(edge, {"nodes", "constraints"}, at);
        const auto [ia, ib] = NodePair(t, edge["nodes"], at + ": field 'nodes'");
        for (const auto& [x, y] : constrained_pairs) {
          SEEKSIM_THROW_UNLESS(!((x == ia && y == ib) || (x == ib && y == ia)),
                               at << ": the pair [" << t.node_ids[ia] << ", " << t.node_ids[ib]
                                  << "] has its constraints already; list them under one entry");
        }
        constrained_pairs.push_back({ia, ib});
        const YAML::Node list = ConstraintList(edge, at);
        for (size_t i = 0; i < list.size(); ++i) {
          const std::string where = at + ".constraints[" + std::to_string(i) + "]";
          TemplateConstraint c;
          c.constraint = MakeConstraint(list[i], where);
          SEEKSIM_THROW_UNLESS(c.constraint->kind() == Constraint::Kind::kEdge,
                               where << ": '" << c.constraint->type() << "' is a node constraint; put it under 'nodes'");
          c.edge_a = ia;
          c.edge_b = ib;
          c.name = c.constraint->type() + "(" + t.node_ids[ia] + "," + t.node_ids[ib] + ")";
          t.constraints.push_back(std::move(c));
        }
      }
    }
    const YAML::Node templates = root["templates"];
    SEEKSIM_THROW_UNLESS(templates && templates.IsSequence() && templates.size() > 0,
                         source << ": field 'templates' must be a non-empty list");
    for (size_t g = 0; g < templates.size(); ++g) {
      const YAML::Node tg = templates[g];
      const std::string at = source + ": templates[" + std::to_string(g) + "]";
      yaml::CheckKeys(tg, {"name", "nodes", "edges"}, at);
      TemplateGraph graph;
      graph.name = yaml::StringOr(tg, "name", "templates[" + std::to_string(g) + "]", at);
      for (const TemplateGraph& other : t.templates) {
        SEEKSIM_THROW_UNLESS(other.name != graph.name, at << ": field 'name' = '" << graph.name << "' is used by an earlier template");
      }
      SEEKSIM_THROW_UNLESS(tg["nodes"] && tg["nodes"].IsSequence() && tg["nodes"].size() > 0,
                           at << ": field 'nodes' must be a non-empty list");
      for (size_t k = 0; k < tg["nodes"].size(); ++k) {
        const std::string what = at + ": field 'nodes[" + std::to_string(k) + "]'";
        const int i = NodeNamed(t, tg["nodes"][k], what);
        SEEKSIM_THROW_UNLESS(std::find(graph.nodes.begin(), graph.nodes.end(), i) == graph.nodes.end(),
                             what << " lists node '" << t.node_ids[i] << "' twice");
        graph.nodes.push_back(i);
      }
      if (tg["edges"]) {
        SEEKSIM_THROW_UNLESS(tg["edges"].IsSequence(), at << ": field 'edges' must be a list of [a, b]");
        for (size_t k = 0; k < tg["edges"].size(); ++k) {
          const std::string what = at + ": field 'edges[" + std::to_string(k) + "]'";
          const auto [a, b] = NodePair(t, tg["edges"][k], what);
          for (int end : {a, b}) {
            SEEKSIM_THROW_UNLESS(std::find(graph.nodes.begin(), graph.nodes.end(), end) != graph.nodes.end(),
                                 what << " joins node '" << t.node_ids[end] << "', which is not in this template's nodes");
          }
          for (const TemplateEdge& other : graph.edges) {
            SEEKSIM_THROW_UNLESS(!((other.a == a && other.b == b) || (other.a == b && other.b == a)),
                                 what << " repeats the edge [" << t.node_ids[a] << ", " << t.node_ids[b] << "]");
          }
          graph.edges.push_back({a, b});
        }
      }
      t.templates.push_back(std::move(graph));
    }
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(source << ": malformed template (line " << e.mark.line + 1 << "): " << e.msg);
  }
  // Names identify constraints in order files: a repeated kind on one node becomes "size(top)#2".
  for (size_t i = 0; i < t.constraints.size(); ++i) {
    int repeats = 1;
    for (size_t j = 0; j < i; ++j) repeats += t.constraints[j].name == t.constraints[i].name;
    if (repeats > 1) t.constraints[i].name += "#" + std::to_string(repeats);
  }
  return t;
}

}  // namespace seeksim::detector::graph
