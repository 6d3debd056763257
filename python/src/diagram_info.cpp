#include "python/src/diagram_info.hpp"

#include "framework/engine/registry.hpp"
#include "framework/engine/simulator.hpp"
#include "framework/io/run_output.hpp"

namespace flotilla::python {

namespace {

Json block_info(const SystemBlock& sb) {
  Json inputs = Json::array();
  const auto& in = sb.block->input_ports();
  for (std::size_t i = 0; i < in.size(); ++i)
    inputs.push_back({{"name", in[i].name},
                      {"width", in[i].width},
                      {"source", i < sb.input_sources.size() ? sb.input_sources[i] : ""}});
  Json outputs = Json::array();
  for (const auto& p : sb.block->output_ports())
    outputs.push_back({{"name", p.name}, {"width", p.width}});
  Json info = {{"name", sb.name},
               {"type", sb.type},
               {"origin", sb.origin},
               {"inputs", inputs},
               {"outputs", outputs},
               {"continuous_states", sb.block->continuous_state_size()},
               {"discrete_states", sb.block->discrete_state_size()},
               {"sample_time", nullptr}};
  if (const auto& st = sb.block->sample_time())
    info["sample_time"] = {{"period", st->period}, {"offset", st->offset}};
  return info;
}

Json port_docs(const std::vector<PortDoc>& ports) {
  Json list = Json::array();
  for (const auto& p : ports)
    list.push_back({{"name", p.name}, {"width", p.width}, {"doc", p.doc}});
  return list;
}

}  // namespace

Json diagram_info(const LoadedDiagram& diagram) {
  Json blocks = Json::array();
  for (const auto& sb : diagram.system.blocks()) blocks.push_back(block_info(sb));
  Json variants = Json::array();
  for (const auto& v : diagram.variants)
    variants.push_back({{"path", v.path},
                        {"name", v.name},
                        {"choice", v.choice},
                        {"choices", v.choices},
                        {"origin", v.origin}});
  Json log = Json::array();
  for (const auto& [name, reference] : diagram.log)
    log.push_back(
        {{"name", name}, {"signal", reference}, {"width", diagram.system.signal(reference).width}});
  Json metrics = Json::array();
  for (const auto& m : diagram.metrics)
    metrics.push_back({{"name", m.name}, {"description", m.description}, {"labels", m.labels}});
  const Json report = run_report(diagram, diagram.solver, RunResult{});
  return {{"file", diagram.file},
          {"name", diagram.name},
          {"description", diagram.description},
          {"blocks", blocks},
          {"parameters", diagram.parameters},
          {"variants", variants},
          {"solver", report["solver"]},
          {"size", report["size"]},
          {"log", log},
          {"metrics", metrics},
          {"plugins", diagram.plugins},
          {"conditions", conditions_json(diagram.conditions)}};
}

Json block_catalog() {
  const Registry& registry = Registry::global();
  Json catalog = Json::array();
  for (const BlockType* t : registry.all()) {
    Json params = Json::array();
    for (const auto& p : t->params)
      params.push_back({{"name", p.name},
                        {"type", p.type},
                        {"required", p.default_value.empty()},
                        {"default", p.default_value},
                        {"doc", p.doc}});
    const std::string origin = registry.origin(t->name);
    catalog.push_back({{"name", t->name},
                       {"category", t->category},
                       {"summary", t->summary},
                       {"plugin", origin.empty() ? Json(nullptr) : Json(origin)},
                       {"inputs", port_docs(t->inputs)},
                       {"outputs", port_docs(t->outputs)},
                       {"params", params}});
  }
  return catalog;
}

}  // namespace flotilla::python
