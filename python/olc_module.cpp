// _olc, the extension of the Python package olc (docs/python.md): the
// reader, the importers and olc_check's analysis behind three functions that
// take and give text (olc-mdp/1 in, olc-report/2 out). No value is computed
// here; python/olc/__init__.py turns the report into Python numbers.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/check_report.hpp"
#include "mdp/import_instance.hpp"
#include "mdp/json_io.hpp"
#include "mdp/limits.hpp"
#include "olc/version.hpp"

namespace py = pybind11;

namespace {

using namespace olc;

// The floating modes' reading (sums within 1e-9 of 1): an instance one of the
// scalars accepts loads; the analysis reads it again for its scalar.
ReadOptions tolerant_reading() {
  ReadOptions options;
  options.sum_tolerance = Rational(1, 1000000000);
  return options;
}

// An importer names its options as olc_check's ("--gamma"); Python's are
// from_arrays' keywords.
std::string keyword_name(const std::string& path) {
  if (path.rfind("--", 0) != 0) return path;
  const std::string option = path.substr(2);
  return option == "behaviour" ? "pi" : option;
}

// Runs `work` with the errors of olc_check turned into Python's: a bad input
// is a ValueError with olc_check's one line ("NAME: PATH: message", its
// "olc_check: " prefix left out); an importer's message names where itself.
template <class Work>
auto translating_errors(const std::string& name, bool imported, const Work& work) {
  try {
    return work();
  } catch (const IoError& e) {
    throw py::value_error(e.file + ": " + e.what());
  } catch (const InputError& e) {
    if (imported) throw py::value_error(keyword_name(e.path) + ": " + e.what());
    throw py::value_error(name + ": " + e.path + ": " + e.what());
  } catch (const ChunkLimitError& e) {
    throw py::value_error(name + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw;                             // MemoryError
  } catch (const std::exception& e) {  // a limit or a non-convergence
    throw std::runtime_error(name + ": " + e.what());
  }
}

// What Python shows of a loaded instance (the rest is in its text).
py::dict describe(const std::string& text, const std::string& name) {
  const Instance<Rational> instance =
      translating_errors(name, false, [&] { return read_instance_string(text, tolerant_reading()); });
  py::dict out;
  out["states"] = instance.mdp.state_names;
  out["actions"] = instance.mdp.action_names;
  out["gamma"] = to_text(instance.mdp.gamma);
  out["h"] = instance.h;
  out["n"] = instance.n;
  return out;
}

// The olc-mdp/1 text of pymdptoolbox arrays (as JSON) and their data,
// converted as `olc_check --from mdptoolbox` does (docs/importers.md).
std::string import_arrays(const std::string& model, const std::string& gamma, int h, int n,
                          const std::optional<std::string>& behaviour, const std::optional<std::string>& episodes,
                          const std::vector<std::string>& init, const std::string& snap) {
  const std::string model_name = "from_arrays", behaviour_name = "from_arrays pi",
                    episodes_name = "from_arrays episodes";
  ImportRequest request;
  request.format = "mdptoolbox";
  request.files = {model_name};
  request.gamma = gamma;
  request.snap = snap;
  request.h = h;
  request.n = n;
  request.init = init;
  std::map<std::string, std::string> texts{{model_name, model}};
  if (behaviour) request.behaviour = behaviour_name, texts[behaviour_name] = *behaviour;
  if (episodes) request.episodes = episodes_name, texts[episodes_name] = *episodes;
  if (behaviour && episodes) throw py::value_error("from_arrays: give pi or episodes, not both");
  return translating_errors(model_name, true, [&] { return write_instance_json(import_instance(request, texts)); });
}

// olc_check --json on the instance `text`: the olc-report/2 object as text.
std::string analyse(const std::string& text, const std::string& name, std::string scalar, int digits, bool chunks,
                    std::uint64_t max_chunks, bool exact_recheck, unsigned threads, bool all_states,
                    const std::string& uncovered) {
  if (scalar == "rational") scalar = "exact";
  if (scalar != "exact" && scalar != "mpfr" && scalar != "double")
    throw py::value_error("scalar: \"" + scalar + "\" is not one of exact (or rational), mpfr, double");
  // The ranges of olc_check's --digits, --max-chunks and --threads.
  if (digits < 50 || digits > 100000) throw py::value_error("digits: must be in [50, 100000]");
  if (max_chunks < 1 || max_chunks > max_chunks_flag) throw py::value_error("max_chunks: must be in [1, 2^62]");
  if (threads > 1024) throw py::value_error("threads: must be in [0, 1024]");
  const auto completion = parse_completion(uncovered);
  if (!completion) throw py::value_error("uncovered: \"" + uncovered + "\" is not one of chunk, action");
  const CheckSettings settings{scalar, digits, chunks, max_chunks, exact_recheck, all_states, *completion};
  py::gil_scoped_release unlocked;
  set_worker_threads(threads);
  return translating_errors(name, false, [&] {
    auto read = [&](const ReadOptions& options) { return read_instance_string(text, options); };
    return with_instance_in_scalar(
        read, ReadOptions{}, settings, [&](const auto& instance, const Instance<Rational>* recheck) {
          return report_json(instance, check_analysis(instance, settings, recheck), settings).dump();
        });
  });
}

}  // namespace

PYBIND11_MODULE(_olc, m) {
  m.doc() = "olc's reader, importers and analysis (use the package olc; docs/python.md)";
  m.attr("version") = OLC_VERSION;
  m.attr("max_chunks") = Limits{}.max_chunks;
  m.def("describe", &describe, py::arg("text"), py::arg("name"),
        "Reads an olc-mdp/1 instance; its names, gamma (p/q), h and n. ValueError: the reader's message.");
  m.def("import_arrays", &import_arrays, py::arg("model"), py::arg("gamma"), py::arg("h"), py::arg("n"),
        py::arg("behaviour"), py::arg("episodes"), py::arg("init"), py::arg("snap"),
        "pymdptoolbox arrays {\"P\": ..., \"R\": ...} as JSON and their data, imported as olc_check --from "
        "mdptoolbox does; the olc-mdp/1 text.");
  m.def("analyse", &analyse, py::arg("text"), py::arg("name"), py::arg("scalar"), py::arg("digits"), py::arg("chunks"),
        py::arg("max_chunks"), py::arg("exact_recheck"), py::arg("threads"), py::arg("all_states"),
        py::arg("uncovered"), "olc_check --json on an olc-mdp/1 text: the olc-report/2 object as JSON text.");
}
