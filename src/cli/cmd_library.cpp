// quadevo library add|show|controller: the controller library of labelled genomes that
// `quadevo adapt` switches between (docs/formats.md#controller-library).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "adapt/library.hpp"
#include "cli/commands.hpp"
#include "config/run_config.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "cpg/network.hpp"
#include "genome/expand.hpp"

namespace quadevo::cli {

namespace {

struct LibraryAddOptions {
  std::string library_file;
  std::string run_dir;
  std::string label;
  bool replace = false;
};

struct LibraryControllerOptions {
  std::string library_file;
  std::string adapt_config;  // a run config whose [adapt] controller keys go into the library
  std::string out;           // "" = the library file itself
  bool clear = false;
};

struct LibraryShowOptions {
  std::string library_file;
  bool json = false;
};

nlohmann::ordered_json entry_summary(const LibraryEntry& e, int index) {
  const Network net = expand(e.genome);
  const NetworkCost cost = network_cost(net, e.cpg.substeps);
  nlohmann::ordered_json j;
  j["index"] = index;
  j["label"] = e.label;
  j["class"] = to_string(e.condition.cls);
  if (e.condition.cls == GroundClass::kSlope) j["slope_deg"] = e.condition.slope_deg;
  j["joints"] = e.genome.joint_count();
  j["neurons_per_joint"] = e.genome.neurons_per_joint_text();
  j["neurons"] = net.neuron_count();
  j["synapses"] = cost.synapses;
  j["multiply_adds"] = cost.multiply_adds;
  if (e.genome_meta.is_object() && e.genome_meta.contains("result")) j["evolved"] = e.genome_meta.at("result");
  if (!e.source.is_null()) j["source"] = e.source;
  if (!e.genome_file.empty()) j["genome_file"] = e.genome_file;
  return j;
}

void show(const ControllerLibrary& lib, const std::string& file, bool as_json) {
  if (as_json) {
    nlohmann::ordered_json out;
    out["file"] = file;
    out["entries"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < lib.entries.size(); ++i) out["entries"].push_back(entry_summary(lib.entries[i], static_cast<int>(i)));
    if (lib.controller) out["controller"] = controller_settings_json(*lib.controller);
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << file << ": " << lib.entries.size() << (lib.entries.size() == 1 ? " entry" : " entries")
            << (lib.controller ? ", with the controller's settings (quadevo adapt uses them):\n  " +
                                     controller_settings_json(*lib.controller).dump() + "\n"
                               : ", no controller settings (quadevo adapt uses the built-in ones)\n");
  std::printf("%-3s %-14s %-6s %6s %-10s %7s %8s %9s  %s\n", "#", "label", "class", "joints", "neurons/j", "neurons",
              "synapses", "mult-add", "source");
  for (std::size_t i = 0; i < lib.entries.size(); ++i) {
    const LibraryEntry& e = lib.entries[i];
    const nlohmann::ordered_json s = entry_summary(e, static_cast<int>(i));
    std::string source = e.genome_file.empty() ? std::string() : "file " + e.genome_file;
    if (e.source.is_object() && e.source.contains("run")) source = e.source.at("run").get<std::string>();
    if (s.contains("evolved")) {
      const auto& r = s.at("evolved");
      char buf[96];
      std::snprintf(buf, sizeof buf, " (fitness %.3f, %.2f m, tilt %.2f deg)", r.value("fitness", 0.0),
                    r.value("distance", 0.0), r.value("tilt", 0.0));
      source += buf;
    }
    std::printf("%-3zu %-14s %-6s %6d %-10s %7d %8d %9ld  %s\n", i, e.label.c_str(), to_string(e.condition.cls),
                e.genome.joint_count(), e.genome.neurons_per_joint_text().c_str(), s.at("neurons").get<int>(),
                s.at("synapses").get<int>(), s.at("multiply_adds").get<long>(), source.c_str());
  }
}

void run_add(const LibraryAddOptions& o) {
  const std::filesystem::path path = o.library_file;
  LibraryEntry entry = entry_from_run(o.run_dir, o.label);
  ControllerLibrary lib;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) lib = load_library_file(path);
  const int existing = lib.find(entry.label);
  if (existing >= 0 && !o.replace) {
    throw_input_error(o.library_file, "entries[" + std::to_string(existing) + "].label",
                      "a label that is not in the library yet (or --replace)", "'" + entry.label + "' already there");
  }
  if (existing >= 0) {
    lib.entries[static_cast<std::size_t>(existing)] = std::move(entry);
  } else {
    lib.entries.push_back(std::move(entry));
  }
  write_file_atomic(path, library_to_text(lib));
  // Read back what was written: the file must load as it is documented.
  show(load_library_file(path), o.library_file, false);
}

void run_controller(const LibraryControllerOptions& o) {
  ControllerLibrary lib = load_library_file(o.library_file);
  if (o.clear) {
    lib.controller.reset();
  } else {
    const RunConfig c = load_config_file(o.adapt_config);
    check_removed_adapt_keys(c.adapt, o.adapt_config);
    lib.controller = ControllerSettings{c.adapt.estimator, c.adapt.switching};
  }
  const std::string out = o.out.empty() ? o.library_file : o.out;
  // Embedded genomes: --out may be in another folder than the genome files' relative paths.
  if (!o.out.empty())
    for (LibraryEntry& e : lib.entries) e.genome_file.clear();
  write_file_atomic(out, library_to_text(lib));
  show(load_library_file(out), out, false);
}

}  // namespace

void add_library_command(CLI::App& app, int& status) {
  CLI::App* library = app.add_subcommand(
      "library", "Controller library: labelled genomes for quadevo adapt (format: docs/formats.md#controller-library)");
  library->require_subcommand(1);

  auto add_opts = std::make_shared<LibraryAddOptions>();
  CLI::App* add = library->add_subcommand("add", "Add the best genome of a run directory (DIR/best.json) to LIB.json");
  add->add_option("library", add_opts->library_file, "Library JSON file (created if missing)")->required();
  add->add_option("dir", add_opts->run_dir, "Run directory of quadevo evolve")->required();
  add->add_option("--label", add_opts->label,
                  "Condition the genome is for, a terrain spec without a course: flat, rough, slope:14, ... "
                  "(default: the run's terrain)");
  add->add_flag("--replace", add_opts->replace, "Replace an entry with the same label");
  add->callback([add_opts, &status] {
    run_add(*add_opts);
    status = 0;
  });

  auto ctl = std::make_shared<LibraryControllerOptions>();
  CLI::App* controller = library->add_subcommand(
      "controller", "Set the controller's settings a library carries (quadevo adapt LIB uses them unless given others)");
  controller->add_option("library", ctl->library_file, "Library JSON file")->required();
  CLI::Option* from = controller->add_option("--adapt-config", ctl->adapt_config,
                                             "Run config TOML whose [adapt] estimator and switching keys the library takes, "
                                             "e.g. the adapt.toml of quadevo adapt tune");
  CLI::Option* clear = controller->add_flag("--clear", ctl->clear, "Remove the library's settings (back to the built-in ones)");
  from->excludes(clear);
  controller->add_option("--out", ctl->out, "Write the result here instead of over the library");
  controller->callback([ctl, from, clear, &status] {
    if (from->count() == 0 && clear->count() == 0)
      throw_input_error("library controller", "--adapt-config", "a settings file, or --clear", "neither");
    run_controller(*ctl);
    status = 0;
  });

  auto show_opts = std::make_shared<LibraryShowOptions>();
  CLI::App* show_cmd = library->add_subcommand("show", "List a library's entries: label, class, structure, cost, source");
  show_cmd->add_option("library", show_opts->library_file, "Library JSON file")->required();
  show_cmd->add_flag("--json", show_opts->json, "Print one JSON object instead of a table");
  show_cmd->callback([show_opts, &status] {
    show(load_library_file(show_opts->library_file), show_opts->library_file, show_opts->json);
    status = 0;
  });
}

}  // namespace quadevo::cli
