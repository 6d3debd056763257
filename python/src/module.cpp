// flotilla._flotilla: the C++ side of the Python API (python/flotilla/ is the Python side,
// which every user-facing function and docstring lives in). Values cross as JSON text
// where they are JSON in the files (parameters, metrics, reports), as NumPy arrays where
// they are a run's log.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "blocks/builtin_blocks.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/message_text.hpp"
#include "framework/engine/plugins.hpp"
#include "framework/engine/version.hpp"
#include "framework/io/json_file.hpp"
#include "framework/io/json_loader.hpp"
#include "python/src/diagram_info.hpp"
#include "python/src/linearize_binding.hpp"
#include "python/src/run_binding.hpp"
#include "python/src/studies_binding.hpp"

namespace py = pybind11;
using namespace flotilla;

namespace {

// A loaded, built diagram; Python's Diagram holds one. Its runs take turns: a block may
// keep scratch between calls (Fcn's evaluation stack, a delay's history), so two runs of
// one System at once would share it. Diagrams loaded apart run in parallel.
struct DiagramHandle {
  std::shared_ptr<const LoadedDiagram> diagram;
  std::shared_ptr<std::mutex> running = std::make_shared<std::mutex>();
};

// The Python layer's options: variant choices, and parameter values as one JSON object.
LoadOptions load_options(const std::map<std::string, std::string>& variants,
                         const std::string& parameters_json, std::int64_t max_blocks) {
  LoadOptions options;
  options.variants = variants;
  const Json parameters = parse_json_text(parameters_json, "params");
  for (const auto& [name, value] : parameters.items()) options.parameters[name] = value;
  if (max_blocks <= 0) throw DiagramError("max_blocks: expected a positive number of blocks");
  options.max_blocks = max_blocks;
  options.style = OverrideStyle::kPython;
  return options;
}

template <typename Load>
DiagramHandle load_with(Load load) {
  py::gil_scoped_release release;
  const std::lock_guard<std::recursive_mutex> loading(python::load_mutex());
  return DiagramHandle{std::make_shared<const LoadedDiagram>(load())};
}

// flotilla.DiagramError(message, file, pointer) and flotilla.FlotillaError(message): the
// classes are the Python layer's (python/flotilla/_errors.py). The message is the command
// line's, bounded as it bounds it.
void raise_python(const char* class_name, const std::string& message, py::object file,
                  py::object pointer) {
  py::object cls = py::module_::import("flotilla._errors").attr(class_name);
  py::object error = cls(bounded_message(message), file, pointer);
  PyErr_SetObject(cls.ptr(), error.ptr());
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const DiagramError& e) {
    py::object file = py::none(), pointer = py::none();
    if (const auto& at = e.location()) {
      if (!at->file.empty()) file = py::str(at->file);
      if (!at->pointer.empty()) pointer = py::str(at->pointer);
    }
    // A block's parameter errors (Params) begin their message with the JSON path
    // ("/blocks/3/params/gain: expected ..."); the file is the error's location.
    const std::string& message = e.message();
    if (pointer.is_none() && !message.empty() && message[0] == '/')
      if (const auto end = message.find(": "); end != std::string::npos)
        pointer = py::str(message.substr(0, end));
    raise_python("DiagramError", e.what(), file, pointer);
  } catch (const Error& e) {
    raise_python("FlotillaError", e.what(), py::none(), py::none());
  }
}

}  // namespace

PYBIND11_MODULE(_flotilla, m) {
  link_builtin_blocks();
  m.doc() = "The C++ core of flotilla (use the flotilla package, not this module).";
  m.attr("version") = kFlotillaVersion;
  m.attr("plugin_abi") = FLOTILLA_PLUGIN_ABI_VERSION;
  py::register_exception_translator(&translate);

  py::class_<DiagramHandle>(m, "DiagramHandle")
      .def("info", [](const DiagramHandle& h) { return python::diagram_info(*h.diagram).dump(); })
      .def(
          "run",
          [](const DiagramHandle& h, const py::dict& overrides,
             const std::optional<std::string>& out) {
            return python::run_diagram(*h.diagram, python::overrides_from(overrides), out,
                                       *h.running);
          },
          py::arg("overrides"), py::arg("out"))
      .def(
          "linearize",
          [](const DiagramHandle& h, const py::dict& overrides, const std::vector<double>& at,
             const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
            return python::linearize_points(*h.diagram, python::overrides_from(overrides), at,
                                            inputs, outputs, *h.running);
          },
          py::arg("overrides"), py::arg("at"), py::arg("inputs"), py::arg("outputs"));

  m.def(
      "load",
      [](const std::string& path, const std::map<std::string, std::string>& variants,
         const std::string& parameters, std::int64_t max_blocks) {
        LoadOptions options = load_options(variants, parameters, max_blocks);
        return load_with([&] { return load_diagram(path, options); });
      },
      py::arg("path"), py::arg("variants"), py::arg("parameters"), py::arg("max_blocks"));
  m.def(
      "load_text",
      [](const std::string& text, const std::string& path,
         const std::map<std::string, std::string>& variants, const std::string& parameters,
         std::int64_t max_blocks) {
        LoadOptions options = load_options(variants, parameters, max_blocks);
        return load_with([&] { return load_diagram_text(text, path, options); });
      },
      py::arg("text"), py::arg("path"), py::arg("variants"), py::arg("parameters"),
      py::arg("max_blocks"));
  m.def(
      "compare_into",
      [](const std::string& diagram, const std::string& variant,
         const std::vector<std::string>& choices, const std::map<std::string, std::string>& fixed,
         const std::string& parameters, const py::dict& overrides, const std::string& out,
         bool figures, std::int64_t max_blocks) {
        return python::compare_into(diagram, variant, choices,
                                    load_options(fixed, parameters, max_blocks),
                                    python::overrides_from(overrides), out, figures);
      },
      py::arg("diagram"), py::arg("variant"), py::arg("choices"), py::arg("fixed"),
      py::arg("parameters"), py::arg("overrides"), py::arg("out"), py::arg("figures"),
      py::arg("max_blocks"));
  m.def("sweep", &python::run_sweep, py::arg("path"), py::arg("text"), py::arg("t_final"),
        py::arg("seeds"), py::arg("out"), py::arg("max_blocks"));
  m.def("catalog", [] {
    std::string text;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::recursive_mutex> loading(python::load_mutex());
      text = python::block_catalog().dump();
    }
    return text;
  });
  m.def(
      "load_plugin",
      [](const std::string& path) {
        py::gil_scoped_release release;
        const std::lock_guard<std::recursive_mutex> loading(python::load_mutex());
        try {
          return load_plugin(find_plugin(path, "")).path;
        } catch (const DiagramError& e) {
          throw DiagramError(SourceLocation{path, ""}, e.message());
        }
      },
      py::arg("path"));
  m.attr("default_max_blocks") = kDefaultMaxBlocks;
}
