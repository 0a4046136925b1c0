#include "mdp/import_instance.hpp"

#include <optional>

#include "mdp/import_behaviour.hpp"
#include "mdp/import_gymnasium.hpp"
#include "mdp/import_mdptoolbox.hpp"
#include "mdp/import_prism.hpp"
#include "mdp/json_io.hpp"

namespace olc {

namespace {

std::string extension(const std::string& path) {
  auto dot = path.rfind('.');
  auto slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

Rational option_number(const std::string& text, const std::string& option) {
  auto q = parse_rational(text);
  if (!q) throw InputError(option, "\"" + text + "\" is not a number (write p/q, a decimal or an integer)");
  return *q;
}

using Texts = std::map<std::string, std::string>;

// The contents of `path`: from `texts` when it is there, else the file's.
std::string text_of(const std::string& path, const Texts& texts) {
  auto it = texts.find(path);
  return it != texts.end() ? it->second : read_text_file(path);
}

ImportedModel import_model(const ImportRequest& o, const Rational& gamma, const NumberRules& rules,
                           const Texts& texts) {
  auto read_text_file = [&](const std::string& path) { return text_of(path, texts); };
  if (o.format == "gymnasium") {
    if (o.files.size() != 1) throw InputError("gymnasium", "takes one file (env.P as JSON)");
    return import_gymnasium(read_text_file(o.files[0]), o.files[0], gamma, rules);
  }
  if (o.format == "mdptoolbox") {
    if (o.files.size() == 1 && (extension(o.files[0]) == ".json" || o.files[0] == "-" || texts.count(o.files[0]))) {
      if (!o.rewards.empty()) throw InputError("--rewards", "is for CSV input; a JSON file carries R itself");
      return import_mdptoolbox_json(read_text_file(o.files[0]), o.files[0], gamma, rules);
    }
    std::vector<NamedText> p, r;
    for (const auto& f : o.files) p.push_back({f, read_text_file(f)});
    for (const auto& f : o.rewards) r.push_back({f, read_text_file(f)});
    return import_mdptoolbox_csv(p, r, gamma, rules);
  }
  PrismFiles files;
  bool have_tra = false;
  for (const auto& f : o.files) {
    std::string ext = extension(f);
    auto slot = [&](std::optional<NamedText>& into) {
      if (into) throw InputError(f, "a second " + ext + " file");
      into = NamedText{f, read_text_file(f)};
    };
    if (ext == ".tra") {
      if (have_tra) throw InputError(f, "a second .tra file");
      files.tra = {f, read_text_file(f)};
      have_tra = true;
    } else if (ext == ".sta") {
      slot(files.sta);
    } else if (ext == ".lab") {
      slot(files.lab);
    } else if (ext == ".srew") {
      slot(files.srew);
    } else if (ext == ".trew") {
      slot(files.trew);
    } else {
      throw InputError(display_name(f), "not a PRISM explicit file (expected .tra, .sta, .lab, .srew or .trew)");
    }
  }
  if (!have_tra) throw InputError("prism", "needs the .tra file");
  return import_prism(files, gamma, rules);
}

}  // namespace

Instance<Rational> import_instance(const ImportRequest& o) { return import_instance(o, {}); }

Instance<Rational> import_instance(const ImportRequest& o, const Texts& texts) {
  if (o.format != "gymnasium" && o.format != "mdptoolbox" && o.format != "prism")
    throw InputError("format", "\"" + o.format + "\" is not one of gymnasium, mdptoolbox, prism");
  if (o.gamma.empty()) throw InputError("--gamma", "is required: " + o.format + " input carries no discount");
  Rational gamma = option_number(o.gamma, "--gamma");
  if (gamma < 0 || gamma >= 1) throw InputError("--gamma", "must be in [0, 1), got " + to_text(gamma));
  NumberRules rules;
  rules.snap = option_number(o.snap, "--snap");
  if (rules.snap < 0) throw InputError("--snap", "must not be negative");
  DataOptions data;
  data.h = o.h;
  data.n = o.n;
  data.initial = o.init;
  data.rules = rules;
  ImportedModel model = import_model(o, gamma, rules, texts);
  if (!o.behaviour.empty()) return with_policy(model, text_of(o.behaviour, texts), o.behaviour, data);
  if (!o.episodes.empty()) return with_episodes(model, text_of(o.episodes, texts), o.episodes, data);
  return with_uniform_behaviour(model, data);
}

}  // namespace olc
