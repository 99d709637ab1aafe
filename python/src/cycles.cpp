// dpem.Cycle: driving cycles from numpy arrays, by name, from CSV or MAT files, read with the
// same code (and the same error messages) as the command line.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "bindings.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/models/cycle_csv.hpp"
#include "dpem/models/cycle_registry.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/data_error.hpp"
#include "numpy_convert.hpp"

namespace dpem::python {

namespace {

models::Array ToArray(py::handle values, const std::string& what) {
  const std::vector<double> v = ToVector(values, what);
  return Eigen::Map<const models::Array>(v.data(), static_cast<Eigen::Index>(v.size()));
}

models::Cycle MakeCycle(py::handle time, py::handle speed, py::handle grade, py::handle gear,
                        const std::string& name, const std::string& unit) {
  models::Array t = ToArray(time, "Cycle time");
  models::Array v = ToArray(speed, "Cycle speed");
  if (unit == "km/h") {
    v *= models::kKmhToMps;
  } else if (unit == "mph") {
    v *= models::kMphToMps;
  } else if (unit != "m/s") {
    throw py::value_error("Cycle unit: expected \"m/s\", \"km/h\" or \"mph\", got \"" + unit +
                          "\"");
  }
  models::Array g = grade.is_none() ? models::Array() : ToArray(grade, "Cycle grade");
  models::GearArray gears;
  if (!gear.is_none()) {
    const models::Array gd = ToArray(gear, "Cycle gear");
    gears.resize(gd.size());
    for (Eigen::Index i = 0; i < gd.size(); ++i) {
      if (gd(i) != std::round(gd(i))) {
        throw models::DataError("cycle '" + name + "': gear at sample " + std::to_string(i) +
                                " is not a whole number");
      }
      gears(i) = static_cast<int>(gd(i));
    }
  }
  return models::Cycle(name, std::move(t), std::move(v), std::move(g), std::move(gears));
}

py::array_t<int> GearsToNumpy(const models::GearArray& g) {
  py::array_t<int> out(static_cast<py::ssize_t>(g.size()));
  for (Eigen::Index i = 0; i < g.size(); ++i) out.mutable_data()[i] = g(i);
  return out;
}

models::Cycle LoadNamed(const std::string& spec, const std::string& mat_variables) {
  const models::MatCycleVariables vars =
      mat_variables.empty() ? models::MatCycleVariables{}
                            : models::ParseMatCycleVariables(mat_variables, "mat_variables: ");
  return models::LoadCycle(spec, vars);
}

}  // namespace

void RegisterCycles(py::module_& m) {
  py::class_<models::Cycle>(
      m, "Cycle",
      "A driving cycle: the speed to follow over time, with optional road grade (rad) and gear.\n\n"
      "Cycle(time, speed, grade=None, gear=None, name='custom', unit='m/s') builds one from\n"
      "arrays (time strictly increasing, speed >= 0; unit 'm/s', 'km/h' or 'mph').\n"
      "Cycle.builtin('nedc') and Cycle.from_csv(path) read the others. Stage k covers\n"
      "[t_k, t_k+1] with the mean speed and constant acceleration of that interval.")
      .def(py::init(&MakeCycle), py::arg("time"), py::arg("speed"), py::arg("grade") = py::none(),
           py::arg("gear") = py::none(), py::arg("name") = "custom", py::arg("unit") = "m/s")
      .def_static("builtin", &models::BuiltinCycle, py::arg("name"),
                  "A built-in cycle by name (see dpem.cycles()).")
      .def_static(
          "from_csv", [](const std::string& path) { return models::LoadCycleCsv(path); },
          py::arg("path"),
          "Reads a CSV file with a time (or time_s) column and one of speed_mps, speed_kmh, "
          "speed_mph, optionally grade (rad) and gear; named after the file's stem.")
      .def_static("load", &LoadNamed, py::arg("spec"), py::arg("mat_variables") = "",
                  "A cycle by name (dpem.cycles()), data:cycles/NAME.csv, a CSV or a MAT file, "
                  "as the command line's --cycle; mat_variables as its --cycle-vars.")
      .def_property("name", &models::Cycle::name, &models::Cycle::set_name, "The cycle's name.")
      .def_property_readonly(
          "time", [](const models::Cycle& c) { return ToNumpy(c.time()); }, "Sample times (s).")
      .def_property_readonly(
          "speed", [](const models::Cycle& c) { return ToNumpy(c.speed()); },
          "Sample speeds (m/s).")
      .def_property_readonly(
          "grade", [](const models::Cycle& c) { return ToNumpy(c.grade()); },
          "Road angle per sample (rad), zeros without a grade column.")
      .def_property_readonly(
          "gear",
          [](const models::Cycle& c) -> py::object {
            if (!c.has_gear()) return py::none();
            return GearsToNumpy(c.gear());
          },
          "Gear per sample, or None without a gear column.")
      .def_property_readonly("has_grade", &models::Cycle::has_grade,
                             "Whether the cycle carries a road grade per sample (rad).")
      .def_property_readonly("has_gear", &models::Cycle::has_gear,
                             "Whether the cycle prescribes the gear per sample.")
      .def_property_readonly("num_samples", &models::Cycle::num_samples,
                             "The number of samples (stages + 1).")
      .def_property_readonly("num_stages", &models::Cycle::num_stages, "Samples minus one.")
      .def_property_readonly("duration", &models::Cycle::Duration, "Duration (s).")
      .def_property_readonly("distance", &models::Cycle::Distance, "Distance (m).")
      .def_property_readonly("max_speed", &models::Cycle::MaxSpeed, "Highest speed (m/s).")
      .def_property_readonly("mean_speed", &models::Cycle::MeanSpeed,
                             "Distance over duration, idle time included (m/s).")
      .def_property_readonly("mean_driving_speed", &models::Cycle::MeanDrivingSpeed,
                             "Mean speed over the stages in motion (m/s).")
      .def_property_readonly("idle_share", &models::Cycle::IdleShare,
                             "Share of the duration at standstill.")
      .def_property_readonly("uniform_step", &models::Cycle::UniformStep,
                             "The step when all stages are equally long, else 0.")
      .def(
          "stage_step", [](const models::Cycle& c) { return ToNumpy(c.StageStep()); },
          "h_k per stage (s).")
      .def(
          "stage_speed", [](const models::Cycle& c) { return ToNumpy(c.StageSpeed()); },
          "(v_k + v_k+1) / 2 per stage (m/s).")
      .def(
          "stage_acceleration",
          [](const models::Cycle& c) { return ToNumpy(c.StageAcceleration()); },
          "(v_k+1 - v_k) / h_k per stage (m/s^2).")
      .def(
          "stage_grade", [](const models::Cycle& c) { return ToNumpy(c.StageGrade()); },
          "Mean road angle per stage (rad).")
      .def(
          "stage_gear",
          [](const models::Cycle& c) -> py::object {
            if (!c.has_gear()) return py::none();
            return GearsToNumpy(c.StageGear());
          },
          "The gear at the start of each stage, or None.")
      .def(
          "stage_standstill",
          [](const models::Cycle& c) {
            const models::Mask s = c.StageStandstill();
            py::array_t<bool> out(static_cast<py::ssize_t>(s.size()));
            for (Eigen::Index i = 0; i < s.size(); ++i) out.mutable_data()[i] = s(i);
            return out;
          },
          "True where the vehicle stands still during the stage.")
      .def("resampled", &models::Cycle::Resampled, py::arg("h"),
           "The cycle sampled every h seconds (speed and grade interpolated, gears held).")
      .def("__repr__", [](const models::Cycle& c) {
        std::ostringstream s;
        s.precision(6);
        s << "Cycle('" << c.name() << "', " << c.num_samples() << " samples, " << c.Duration()
          << " s, " << c.Distance() / 1000.0 << " km)";
        return s.str();
      });

  m.def("load_cycle", &LoadNamed, py::arg("spec"), py::arg("mat_variables") = "",
        "A cycle by name, data: path, CSV or MAT file (the command line's --cycle).");
  m.def(
      "known_cycles",
      [] {
        py::list out;
        for (const models::KnownCycle& c : models::KnownCycles()) {
          py::dict d;
          d["name"] = c.name;
          d["description"] = c.description;
          d["source"] = c.source;
          d["licence"] = c.licence;
          d["builtin"] = c.builtin;
          d["file"] = c.builtin ? py::object(py::none()) : py::object(py::str(c.File().string()));
          out.append(d);
        }
        return out;
      },
      "Every cycle known by name (built-in, then the reference data's), as dicts.");
  m.def(
      "data_directory", [] { return models::DataDirectory().string(); },
      "Where reference data is read from: $DPEM_DATA_DIR when set, else a folder found relative "
      "to this module (PREFIX/share/dpem/data, or ../shared/data beside the checkout of its build "
      "tree), else the folder the build was configured with.");
  m.def(
      "data_file", [](const std::string& relative) { return models::DataFile(relative).string(); },
      py::arg("relative"), "A file of the reference data directory, e.g. 'cycles/ftp75.csv'.");
}

}  // namespace dpem::python
