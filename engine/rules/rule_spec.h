// RuleSpec and RulesetSpec: the plain data a ruleset's YAML files are read into (first loading
// phase). Nothing here is checked beyond "the YAML had this shape"; compile_ruleset() (ruleset.h)
// checks and compiles it. Keeping yaml-cpp out of everything but rule_yaml.cc starts here.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "diagnostic.h"

namespace gc2cl {

// Where a value came from, for errors: the YAML file and the 1-based line/col of the key or value.
struct SpecLocation {
  std::string file;
  int line = 0;
  int col = 0;
};

// An error Diagnostic at `loc`, charged to rule `rule` ("" for a ruleset-level problem).
Diagnostic error_at(const SpecLocation& loc, const char* code, const std::string& rule,
                    std::string message, std::string hint = {});

struct ExampleSpec {
  std::string input;
  std::string expect;     // for `examples:`; equal to input for `untouched:`
  bool untouched = false;
  SpecLocation where;
};

struct ConditionSpec {
  std::string hole;
  std::string matches;      // "" = no condition
  std::string not_matches;  // "" = no condition
  SpecLocation where;
};

struct RuleSpec {
  std::string id;
  std::string phase;
  std::string scope;        // host | device | all
  std::string status;       // supported | partial | unsupported
  std::string description;
  std::string note;
  std::string pattern;
  bool has_replace = false;
  std::string replace;
  std::map<std::string, std::map<std::string, std::string>> maps;
  std::vector<ConditionSpec> where;
  std::string inside = "any";       // kernel | device_function | host_function | any
  std::vector<std::string> sees;    // code | preprocessor | comments | strings; empty = [code]
  bool repeat = false;
  std::string message;
  std::string hint;
  std::string severity;             // note | warning | error; "" = warning
  std::string code;                 // "" = GC2CL-W100
  std::vector<ExampleSpec> examples;
  // Locations of individual keys (for errors about their values).
  SpecLocation where_rule;          // the rule's list item
  std::map<std::string, SpecLocation> key_locations;
};

struct LeftoverSpec {
  std::string id;
  std::string scope;     // host | device | all
  std::string pattern;   // plain RE2
  std::string message;
  std::string hint;
  std::string code;      // "" = GC2CL-W301 (device) / GC2CL-W302 (host)
  std::string severity;  // "" = warning
  SpecLocation where;
  std::map<std::string, SpecLocation> key_locations;
};

struct RulesetSpec {
  std::string dir;                    // the folder holding ruleset.yaml
  std::string name;
  std::string description;
  std::vector<std::string> phases;
  std::vector<std::string> rule_dirs; // relative to dir
  std::string default_target;
  std::vector<LeftoverSpec> leftovers;
  std::vector<RuleSpec> rules;        // from rule_dirs and the extra dirs, in load order
  SpecLocation where_phases;
};

}  // namespace gc2cl
