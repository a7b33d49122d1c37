// t2r._core: the C++ side of the Python module `t2r` (python/t2r/__init__.py is the API). Every function answers with
// (exit code, JSON text) as the matching command does with --json; the Python side turns that into result objects or
// raises t2r.Error. Searches run without the GIL.
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "questions.hpp"
#include "t2r/engine/search/heuristic.hpp"

namespace py = pybind11;
using t2r::python::Problem;

namespace {

using SourceArg = std::tuple<bool, std::string, std::string>;  // (is_path, path or text, name of the text)
using StartArg =
    std::tuple<std::optional<SourceArg>, std::optional<SourceArg>, std::optional<std::vector<std::string>>>;
using MotionArg = std::tuple<bool, std::string, std::optional<double>>;  // (off, scene, budget_ms)
using Answer = std::pair<int, std::string>;

// The problem as Python holds it: shared, immutable.
struct ProblemHandle {
  std::shared_ptr<const Problem> p;
};

t2r::python::Source source(const SourceArg& s) { return {std::get<0>(s), std::get<1>(s), std::get<2>(s)}; }

t2r::python::StartArgs start(const StartArg& s) {
  t2r::python::StartArgs out;
  if (std::get<0>(s)) out.state = source(*std::get<0>(s));
  if (std::get<1>(s)) out.prefix = source(*std::get<1>(s));
  out.interferences = std::get<2>(s);
  return out;
}

t2r::python::MotionArgs motion(const MotionArg& m) { return {std::get<0>(m), std::get<1>(m), std::get<2>(m)}; }

Answer answer(const t2r::python::Reply& r) { return {r.exit_code, r.document.dump()}; }

std::pair<std::optional<ProblemHandle>, std::string> loaded(const t2r::python::Loaded& l) {
  std::optional<ProblemHandle> h;
  if (l.problem) h = ProblemHandle{l.problem};
  return {h, l.diagnostics.dump()};
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The C++ core of the t2r module; use the functions of `t2r` itself.";

  py::class_<ProblemHandle>(m, "Problem", "A loaded domain and task (immutable).");

  // From the engine's table, so that t2r.plan's docstring names what the planner accepts.
  m.attr("heuristic_names") = py::tuple(py::cast(t2r::engine::search::heuristic_kind_names()));
  const std::string plan_doc =
      "`t2r plan --json`: (exit code, JSON text). Heuristics: " + t2r::engine::search::heuristic_choices_text() + ".";

  m.def(
      "load_files",
      [](const std::string& domain, const std::string& problem) {
        return loaded(t2r::python::load_files(domain, problem));
      },
      py::arg("domain"), py::arg("problem"), "Loads a domain and a task from files: (Problem or None, diagnostics).");
  m.def(
      "load_texts",
      [](const SourceArg& domain, const SourceArg& problem) {
        return loaded(t2r::python::load_texts(source(domain), source(problem)));
      },
      py::arg("domain"), py::arg("problem"), "Loads a domain and a task from texts: (Problem or None, diagnostics).");
  m.def(
      "describe", [](const ProblemHandle& h) { return t2r::python::describe(*h.p).dump(); }, py::arg("problem"),
      "The task's names, objects, facts, goal and interferences as JSON text.");
  m.def(
      "validate",
      [](const ProblemHandle& h, const SourceArg& plan, const std::string& format, const StartArg& s,
         bool allow_undeclared, bool verbose, const MotionArg& mo) {
        return answer(
            t2r::python::validate(*h.p, source(plan), format, start(s), allow_undeclared, verbose, motion(mo)));
      },
      py::call_guard<py::gil_scoped_release>(), "`t2r validate --json`: (exit code, JSON text).");
  m.def(
      "parse_reply",
      [](const ProblemHandle& h, const SourceArg& reply, const StartArg& s, bool allow_undeclared,
         const MotionArg& mo) {
        return answer(t2r::python::parse_reply(*h.p, source(reply), start(s), allow_undeclared, motion(mo)));
      },
      py::call_guard<py::gil_scoped_release>(), "`t2r llm parse --json`: (exit code, JSON text).");
  m.def(
      "feedback",
      [](const ProblemHandle& h, const SourceArg& reply, const StartArg& s, bool allow_undeclared, const MotionArg& mo,
         const std::string& prompts) {
        return answer(t2r::python::feedback(*h.p, source(reply), start(s), allow_undeclared, motion(mo), prompts));
      },
      py::call_guard<py::gil_scoped_release>(), "The repair prompt an LLM method sends after this reply.");
  m.def(
      "offline_prompt",
      [](const ProblemHandle& h, const std::string& prompts) {
        return answer(t2r::python::offline_prompt(*h.p, prompts));
      },
      py::call_guard<py::gil_scoped_release>(), "The Off-Planner's prompt: {\"messages\": [...]}.");
  m.def(
      "plan",
      [](const ProblemHandle& h, const std::string& search, const std::vector<std::string>& heuristics,
         std::optional<double> weight, std::optional<double> time_limit, std::optional<double> node_limit,
         std::optional<double> memory_limit, bool symmetry, bool stubborn_sets, bool incremental, const StartArg& s,
         const MotionArg& mo) {
        t2r::python::SearchArgs a{search,       heuristics, weight,        time_limit, node_limit,
                                  memory_limit, symmetry,   stubborn_sets, incremental};
        return answer(t2r::python::plan(*h.p, a, start(s), motion(mo)));
      },
      py::call_guard<py::gil_scoped_release>(), plan_doc.c_str());
  m.def(
      "simulate",
      [](const ProblemHandle& h, const SourceArg& steps, const StartArg& s, const MotionArg& mo) {
        return answer(t2r::python::simulate(*h.p, source(steps), start(s), motion(mo)));
      },
      py::call_guard<py::gil_scoped_release>(), "Executes steps: the validation and the state where they stopped.");
  m.def(
      "classify_change",
      [](const ProblemHandle& h, const std::string& name, const std::optional<SourceArg>& plan, const StartArg& s,
         double time_limit) {
        std::optional<t2r::python::Source> p;
        if (plan) p = source(*plan);
        return answer(t2r::python::classify_change(*h.p, name, p, start(s), time_limit));
      },
      py::call_guard<py::gil_scoped_release>(), "The impact of one of the task's interferences.");
}
