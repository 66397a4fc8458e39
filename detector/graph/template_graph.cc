#include "detector/graph/template_graph.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/check.h"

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

TargetTemplates TargetTemplates::Load(const std::string& path) {
  std::ifstream in(path);
  SEEKSIM_THROW_UNLESS(in.good(), "cannot read template file '" << path << "'");
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path);
}

TargetTemplates TargetTemplates::Parse(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(source << ": not valid YAML: " << e.what());
  }
  SEEKSIM_THROW_UNLESS(root.IsMap(), source << ": the document must be a map");
  TargetTemplates t;
  try {
    SEEKSIM_THROW_UNLESS(root["target"], source << ": field 'target' is missing");
    t.target = root["target"].as<std::string>();
    SEEKSIM_THROW_UNLESS(root["nodes"] && root["nodes"].IsMap() && root["nodes"].size() > 0,
                         source << ": field 'nodes' must be a non-empty map of node ids");
    for (const auto& kv : root["nodes"]) {
      const std::string id = kv.first.as<std::string>();
      t.node_ids.push_back(id);
      const YAML::Node list = kv.second["constraints"];
      SEEKSIM_THROW_UNLESS(list && list.IsSequence(), source << ": field 'nodes." << id << ".constraints' must be a list");
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string where = source + ": nodes." + id + ".constraints[" + std::to_string(i) + "]";
        TemplateConstraint c;
        c.constraint = MakeConstraint(list[i], where);
        SEEKSIM_THROW_UNLESS(c.constraint->kind() == Constraint::Kind::kNode,
                             where << ": '" << c.constraint->type() << "' is an edge constraint; put it under 'edges'");
        c.node = static_cast<int>(t.node_ids.size()) - 1;
        c.name = c.constraint->type() + "(" + id + ")";
        t.constraints.push_back(std::move(c));
      }
    }
    if (root["edges"]) {
      SEEKSIM_THROW_UNLESS(root["edges"].IsSequence(), source << ": field 'edges' must be a list");
      for (size_t e = 0; e < root["edges"].size(); ++e) {
        const YAML::Node edge = root["edges"][e];
        const std::string field = "edges[" + std::to_string(e) + "]";
        SEEKSIM_THROW_UNLESS(edge["nodes"] && edge["nodes"].IsSequence() && edge["nodes"].size() == 2,
                             source << ": field '" << field << ".nodes' must be [a, b]");
        const std::string a = edge["nodes"][0].as<std::string>(), b = edge["nodes"][1].as<std::string>();
        const int ia = t.node_index(a), ib = t.node_index(b);
        SEEKSIM_THROW_UNLESS(ia >= 0 && ib >= 0 && ia != ib,
                             source << ": field '" << field << ".nodes' = [" << a << ", " << b << "] must name two different nodes");
        const YAML::Node list = edge["constraints"];
        SEEKSIM_THROW_UNLESS(list && list.IsSequence(), source << ": field '" << field << ".constraints' must be a list");
        for (size_t i = 0; i < list.size(); ++i) {
          const std::string where = source + ": " + field + ".constraints[" + std::to_string(i) + "]";
          TemplateConstraint c;
          c.constraint = MakeConstraint(list[i], where);
          SEEKSIM_THROW_UNLESS(c.constraint->kind() == Constraint::Kind::kEdge,
                               where << ": '" << c.constraint->type() << "' is a node constraint; put it under 'nodes'");
          c.edge_a = ia;
          c.edge_b = ib;
          c.name = c.constraint->type() + "(" + a + "," + b + ")";
          t.constraints.push_back(std::move(c));
        }
      }
    }
    SEEKSIM_THROW_UNLESS(root["templates"] && root["templates"].IsSequence() && root["templates"].size() > 0,
                         source << ": field 'templates' must be a non-empty list");
    for (size_t g = 0; g < root["templates"].size(); ++g) {
      const YAML::Node tg = root["templates"][g];
      const std::string field = "templates[" + std::to_string(g) + "]";
      TemplateGraph graph;
      graph.name = tg["name"] ? tg["name"].as<std::string>() : field;
      SEEKSIM_THROW_UNLESS(tg["nodes"] && tg["nodes"].IsSequence() && tg["nodes"].size() > 0,
                           source << ": field '" << field << ".nodes' must be a non-empty list");
      for (const auto& n : tg["nodes"]) {
        const int i = t.node_index(n.as<std::string>());
        SEEKSIM_THROW_UNLESS(i >= 0, source << ": field '" << field << ".nodes' names unknown node '" << n.as<std::string>() << "'");
        graph.nodes.push_back(i);
      }
      if (tg["edges"]) {
        for (const auto& e : tg["edges"]) {
          SEEKSIM_THROW_UNLESS(e.IsSequence() && e.size() == 2, source << ": field '" << field << ".edges' entries must be [a, b]");
          const int a = t.node_index(e[0].as<std::string>()), b = t.node_index(e[1].as<std::string>());
          SEEKSIM_THROW_UNLESS(a >= 0 && b >= 0, source << ": field '" << field << ".edges' names an unknown node");
          graph.edges.push_back({a, b});
        }
      }
      t.templates.push_back(std::move(graph));
    }
  } catch (const YAML::Exception& e) {
    SEEKSIM_THROW(source << ": malformed template: " << e.what());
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
