// JSON values as Python's: the records the CLI writes become the dicts json.loads makes of them.

#include "scenarios/python/bindings.h"

namespace seeksim::python {

py::object ToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace seeksim::python
