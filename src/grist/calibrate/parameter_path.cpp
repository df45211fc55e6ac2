#include "grist/calibrate/parameter_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

namespace grist::calibrate {

namespace {

/// One step of a path: a key, then optionally a selector in brackets: a
/// list index or a pair of material names.
struct Step {
  std::string key;
  bool selected = false;
  bool pair = false;
  std::size_t index = 0;
  std::string a, b;
};

std::string trim(const std::string& s) {
  const auto i = s.find_first_not_of(' '), j = s.find_last_not_of(' ');
  return i == std::string::npos ? std::string() : s.substr(i, j - i + 1);
}

std::vector<Step> parsePath(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i <= path.size()) {
    Step st;
    const std::size_t end = path.find_first_of(".[", i);
    st.key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (st.key.empty()) throw PathError(fmt::format("an empty key at character {} of '{}'", i + 1, path));
    i = end;
    if (i != std::string::npos && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw PathError(fmt::format("'[' without ']' in '{}'", path));
      const std::string inside = path.substr(i + 1, close - i - 1);
      st.selected = true;
      const auto comma = inside.find(',');
      if (comma != std::string::npos) {
        st.pair = true;
        st.a = trim(inside.substr(0, comma));
        st.b = trim(inside.substr(comma + 1));
        if (st.a.empty() || st.b.empty()) throw PathError(fmt::format("'[{}]' in '{}': not a pair of names", inside, path));
      } else {
        if (inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos)
          throw PathError(fmt::format("'[{}]' in '{}': neither a list index nor a pair [a,b]", inside, path));
        st.index = std::stoul(inside);
      }
      i = close + 1;
      if (i < path.size() && path[i] != '.') throw PathError(fmt::format("'{}' after ']' in '{}'", path[i], path));
    }
    steps.push_back(st);
    if (i == std::string::npos || i >= path.size()) break;
    ++i;  // the '.'
    if (i >= path.size()) throw PathError(fmt::format("'{}' ends with '.'", path));
  }
  return steps;
}

/// The node a selector picks out of a list.
YAML::Node select(const YAML::Node& list, const Step& st, const std::string& where) {
  if (!list.IsSequence()) throw PathError(fmt::format("'{}' is not a list", where));
  if (!st.pair) {
    if (st.index >= list.size())
      throw PathError(fmt::format("'{}' has {} entries, no entry {}", where, list.size(), st.index));
    return list[st.index];
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node between = list[k]["between"];
    if (!between || !between.IsSequence() || between.size() != 2) continue;
    const std::string x = between[0].as<std::string>(), y = between[1].as<std::string>();
    if ((x == st.a && y == st.b) || (x == st.b && y == st.a)) return list[k];
  }
  throw PathError(fmt::format("no entry of '{}' is between {} and {}", where, st.a, st.b));
}

/// Walks to the mapping that holds the last key; returns it and the key.
std::pair<YAML::Node, std::string> parentOf(YAML::Node root, const std::string& path) {
  const std::vector<Step> steps = parsePath(path);
  YAML::Node node;
  node.reset(root);
  std::string where;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const Step& st = steps[s];
    const bool last = s + 1 == steps.size();
    if (!node.IsMap()) throw PathError(fmt::format("'{}' is not a mapping", where.empty() ? "the scenario" : where));
    const std::string here = where.empty() ? st.key : where + "." + st.key;
    if (last && !st.selected) return {node, st.key};
    YAML::Node child = node[st.key];
    if (!child) throw PathError(fmt::format("no key '{}' under '{}'", st.key, where.empty() ? "the scenario" : where));
    node.reset(child);  // rebind: yaml-cpp's operator= would overwrite the node it refers to
    where = here;
    if (st.selected) {
      node.reset(select(node, st, where));
      where += st.pair ? fmt::format("[{},{}]", st.a, st.b) : fmt::format("[{}]", st.index);
      if (last) throw PathError(fmt::format("'{}' names a list entry, not a number", where));
    }
  }
  throw PathError("an empty path");
}

double asNumber(const YAML::Node& v, const std::string& path) {
  if (!v.IsScalar()) throw PathError(fmt::format("'{}' holds a {}, not a number", path, v.IsMap() ? "mapping" : "list"));
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw PathError(fmt::format("'{}' holds '{}', not a number", path, v.Scalar()));
  }
}

}  // namespace

void setByPath(YAML::Node root, const std::string& path, double value) {
  auto [parent, key] = parentOf(root, path);
  if (parent[key]) asNumber(parent[key], path);  // a number may only replace a number
  parent[key] = fmt::format("{}", value);
}

double valueAtPath(const YAML::Node& root, const std::string& path) {
  auto [parent, key] = parentOf(YAML::Clone(root), path);
  const YAML::Node v = parent[key];
  if (!v) return std::numeric_limits<double>::quiet_NaN();
  return asNumber(v, path);
}

void resolveFilePaths(YAML::Node root, const std::filesystem::path& baseFolder) {
  if (root.IsMap()) {
    for (auto it = root.begin(); it != root.end(); ++it) {
      if (it->first.as<std::string>() == "file" && it->second.IsScalar()) {
        const std::filesystem::path f = it->second.as<std::string>();
        if (f.is_relative()) it->second = (std::filesystem::absolute(baseFolder) / f).lexically_normal().string();
      } else {
        resolveFilePaths(it->second, baseFolder);
      }
    }
  } else if (root.IsSequence()) {
    for (std::size_t k = 0; k < root.size(); ++k) resolveFilePaths(root[k], baseFolder);
  }
}

}  // namespace grist::calibrate
