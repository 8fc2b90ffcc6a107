#include "world/overrides.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace snookie::world {

std::string yaml_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
namespace {

constexpr long kAppend = -2;

struct Step {
  std::string key;   // a map key, or empty for a list index
  long index = -1;   // kAppend: a new entry at the list's end ("[+]")
  std::string path;  // the key path up to and including this step
};

[[noreturn]] void bad(const Override& o, const std::string& message) {
  throw Error(override_source(o), 0, 0, o.key, message);
}

std::vector<Step> parse_path(const Override& o) {
  const std::string& k = o.key;
  const char* expected = "expected a key path like mission.speed or obstacles[0].radius";
  std::vector<Step> steps;
  size_t i = 0;
  while (i < k.size()) {
    if (k[i] == '[') {
      const size_t close = k.find(']', i);
      if (steps.empty() || close == std::string::npos || close == i + 1) bad(o, expected);
      Step s;
      if (k.compare(i, 3, "[+]") == 0) {
        if (close + 1 != k.size()) bad(o, "expected [+] (a new list entry) last in the key path");
        s.index = kAppend;
        s.path = k;
        steps.push_back(s);
        break;
      }
      for (size_t j = i + 1; j < close; ++j) {
        if (!std::isdigit(static_cast<unsigned char>(k[j])) || close - i > 10) bad(o, expected);
      }
      s.index = std::stol(k.substr(i + 1, close - i - 1));
      i = close + 1;
      if (i < k.size() && k[i] != '.' && k[i] != '[') bad(o, expected);
      if (i < k.size() && k[i] == '.') ++i;
      s.path = k.substr(0, close + 1);
      steps.push_back(s);
      continue;
    }
    size_t end = i;
    while (end < k.size() && k[end] != '.' && k[end] != '[') ++end;
    if (end == i) bad(o, expected);
    Step s;
    s.key = k.substr(i, end - i);
    s.path = k.substr(0, end);
    steps.push_back(s);
    i = end;
    if (i < k.size() && k[i] == '.') {
      ++i;
      if (i == k.size()) bad(o, expected);
    }
  }
  if (steps.empty()) bad(o, expected);
  return steps;
}

// Sets `o`; returns its key path as applied: an appended entry's "[+]" becomes its index.
std::string apply(YAML::Node& root, const Override& o) {
  const std::vector<Step> steps = parse_path(o);
  if (o.value.find_first_not_of(" \t") == std::string::npos)
    bad(o, "expected KEY=VALUE with a value");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::ParserException& e) {
    bad(o, "the value is not YAML: " + e.msg);
  }
  // yaml-cpp: assigning one Node handle to another rewrites the node it refers to; walk with
  // reset() so that only the final assignment changes the tree.
  YAML::Node cur;
  cur.reset(root);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    const bool last = i + 1 == steps.size();
    const std::string parent =
        i == 0 ? std::string("the top level") : "'" + steps[i - 1].path + "'";
    if (s.key.empty() && s.index == kAppend) {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Sequence);  // `obstacles:` left empty
      if (!cur.IsSequence()) bad(o, parent + " is not a list");
      const size_t index = cur.size();
      cur.push_back(value);
      return o.key.substr(0, o.key.size() - 3) + "[" + std::to_string(index) + "]";
    }
    if (s.key.empty()) {
      if (!cur.IsSequence()) bad(o, parent + " is not a list");
      if (static_cast<size_t>(s.index) >= cur.size()) {
        bad(o, parent + " has " + std::to_string(cur.size()) + " entries; no index " +
                   std::to_string(s.index));
      }
      if (last) {
        cur[static_cast<size_t>(s.index)] = value;
        return o.key;
      }
      YAML::Node next = cur[static_cast<size_t>(s.index)];
      cur.reset(next);
      continue;
    }
    if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);  // `mission:` left empty
    if (!cur.IsMap()) bad(o, parent + " is not a map of keys");
    if (last) {
      cur[s.key] = value;
      return o.key;
    }
    if (!cur[s.key]) {
      const bool list = steps[i + 1].index == kAppend;
      cur[s.key] = YAML::Node(list ? YAML::NodeType::Sequence : YAML::NodeType::Map);
    }
    YAML::Node next = cur[s.key];
    cur.reset(next);
  }
  return o.key;
}

bool within(const std::string& key, const std::string& prefix) {
  if (key.compare(0, prefix.size(), prefix) != 0) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

}  // namespace

std::string override_source(const Override& o) {
  return "<override " + o.key + "=" + o.value + ">";
}

std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<Override>& overrides) {
  std::vector<std::string> applied;
  for (const Override& o : overrides) applied.push_back(apply(root, o));
  return applied;
}

Error relocate(const Error& e, const std::vector<Override>& overrides,
               const std::vector<std::string>& applied) {
  // The last override wins where several set the same value.
  for (size_t i = std::min(overrides.size(), applied.size()); i-- > 0;) {
    if (within(e.key(), applied[i])) {
      return Error(override_source(overrides[i]), 0, 0, e.key(), e.message());
    }
  }
  return e;
}

}  // namespace snookie::world
