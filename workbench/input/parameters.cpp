#include "workbench/input/parameters.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace sb {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string p;
  while (std::getline(ss, p, '.'))
    parts.push_back(p);
  return parts;
}

bool pattern_matches(const std::string& pattern, const std::string& key) {
  const auto a = split_key(pattern), b = split_key(key);
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != "*" && a[i] != b[i]) return false;
  return true;
}

const char* type_name(ParamType t) {
  switch (t) {
  case ParamType::number:
    return "a number";
  case ParamType::integer:
    return "an integer";
  case ParamType::boolean:
    return "true or false";
  case ParamType::string:
    return "a string";
  case ParamType::string_list:
    return "a list of strings";
  }
  return "?";
}

std::string node_text(const toml::node& n) {
  std::ostringstream os;
  if (auto s = n.as_string())
    os << '"' << s->get() << '"';
  else
    n.visit([&](const auto& v) { os << v; });
  return os.str();
}

std::string expectation(const ParamDecl& d) {
  std::string e = d.type == ParamType::number ? dimension_name(d.dimension) : type_name(d.type);
  if (d.min)
    e += fmt::format(" {} {}", d.min_exclusive ? ">" : ">=", format_quantity(*d.min, d.dimension));
  if (d.max)
    e += fmt::format(" {} {}", d.max_exclusive ? "<" : "<=", format_quantity(*d.max, d.dimension));
  if (!d.choices.empty()) {
    e += " (one of";
    for (const auto& c : d.choices)
      e += " \"" + c + "\"";
    e += ")";
  }
  return e;
}

} // namespace

// The TOML-facing part of ParameterTable, kept out of the header.
struct ParameterTableAccess {
  static ParamValue convert(const ParameterTable& t, const std::string& key, const ParamDecl& d,
                            const toml::node& n, const std::string& source) {
    auto fail = [&](const std::string& why) {
      return InputError(fmt::format("{}: key '{}' = {}: {}", source, key, node_text(n), why));
    };
    ParamValue v;
    v.type = d.type;
    v.source = source;
    switch (d.type) {
    case ParamType::number: {
      if (auto i = n.as_integer()) {
        v.number = static_cast<double>(i->get());
      } else if (auto f = n.as_floating_point()) {
        v.number = f->get();
      } else if (auto s = n.as_string()) {
        Quantity q;
        try {
          q = parse_quantity(s->get());
        } catch (const std::invalid_argument& e) {
          throw fail(fmt::format("{}; expected {}", e.what(), expectation(d)));
        }
        if (q.had_unit && q.dimension != d.dimension)
          throw fail(fmt::format("expected {}, got {}", dimension_name(d.dimension),
                                 dimension_name(q.dimension)));
        v.number = q.value;
      } else {
        throw fail("expected " + expectation(d));
      }
      if (!std::isfinite(v.number)) throw fail("expected a finite " + expectation(d));
      const bool below = d.min && (d.min_exclusive ? v.number <= *d.min : v.number < *d.min);
      const bool above = d.max && (d.max_exclusive ? v.number >= *d.max : v.number > *d.max);
      if (below || above) throw fail("expected " + expectation(d));
      break;
    }
    case ParamType::integer:
      if (auto i = n.as_integer())
        v.integer = i->get();
      else
        throw fail("expected an integer");
      if ((d.min && v.integer < *d.min) || (d.max && v.integer > *d.max))
        throw fail("expected " + expectation(d));
      break;
    case ParamType::boolean:
      if (auto b = n.as_boolean())
        v.boolean = b->get();
      else
        throw fail("expected true or false");
      break;
    case ParamType::string:
      if (auto s = n.as_string())
        v.text = s->get();
      else
        throw fail("expected a string");
      if (!d.choices.empty() &&
          std::find(d.choices.begin(), d.choices.end(), v.text) == d.choices.end())
        throw fail("expected " + expectation(d));
      break;
    case ParamType::string_list:
      if (auto s = n.as_string()) {
        v.list.push_back(s->get());
      } else if (auto a = n.as_array()) {
        for (const auto& e : *a) {
          if (auto es = e.as_string())
            v.list.push_back(es->get());
          else
            throw fail("expected a list of strings");
        }
      } else {
        throw fail("expected a list of strings");
      }
      break;
    }
    (void)t;
    return v;
  }

  static void store(ParameterTable& t, const std::string& key, const toml::node& n,
                    const std::string& source) {
    const ParamDecl* d = t.schema_.match(key);
    if (!d) {
      const std::string near = t.schema_.nearest(key);
      throw InputError(fmt::format("{}: unknown key '{}'{}", source, key,
                                   near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    t.values_[key] = convert(t, key, *d, n, source);
  }

  static void flatten(ParameterTable& t, const toml::table& table, const std::string& prefix,
                      const std::string& source) {
    for (const auto& [k, node] : table) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (auto sub = node.as_table())
        flatten(t, *sub, key, source);
      else
        store(t, key, node, source);
    }
  }
};

// ---------------------------------------------------------------------------------------------

ParamDecl& Schema::declare(std::string key, ParamType type, Dimension dimension, std::string doc,
                           std::optional<std::string> fallback) {
  ParamDecl d;
  d.key = std::move(key);
  d.type = type;
  d.dimension = dimension;
  d.doc = std::move(doc);
  d.fallback = std::move(fallback);
  decls_.push_back(std::move(d));
  return decls_.back();
}

const ParamDecl* Schema::match(const std::string& key) const {
  for (const auto& d : decls_)
    if (d.key == key) return &d;
  for (const auto& d : decls_)
    if (pattern_matches(d.key, key)) return &d;
  return nullptr;
}

std::string Schema::nearest(const std::string& key) const {
  const auto kp = split_key(key);
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& d : decls_) {
    // Fill a pattern's '*' with the user's own name so "bodies.flyer.materal" suggests
    // "bodies.flyer.material".
    auto pp = split_key(d.key);
    if (pp.size() == kp.size())
      for (size_t i = 0; i < pp.size(); ++i)
        if (pp[i] == "*") pp[i] = kp[i];
    std::string candidate;
    for (size_t i = 0; i < pp.size(); ++i)
      candidate += (i ? "." : "") + pp[i];
    const size_t dist = edit_distance(candidate, key);
    if (dist < best_d) {
      best_d = dist;
      best = candidate;
    }
  }
  return best;
}

std::string Schema::describe() const {
  std::string s = "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const auto& d : decls_)
    s += fmt::format("| `{}` | {} | {} | {} |\n", d.key, expectation(d),
                     d.fallback ? "`" + *d.fallback + "`" : "required", d.doc);
  return s;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1] ? 1u : 0u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// ---------------------------------------------------------------------------------------------

ParameterTable::ParameterTable(const Schema& schema, std::string file_label)
    : schema_(schema), file_(std::move(file_label)) {}

void ParameterTable::load_text(const std::string& text) {
  toml::table table;
  try {
    table = toml::parse(text, file_);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", file_, e.source().begin.line,
                                 e.source().begin.column, std::string(e.description())));
  }
  ParameterTableAccess::flatten(*this, table, "", file_);
}

void ParameterTable::load_file() {
  std::ifstream in(file_);
  if (!in) throw InputError(fmt::format("{}: cannot open file", file_));
  std::stringstream ss;
  ss << in.rdbuf();
  load_text(ss.str());
}

void ParameterTable::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected key=value", assignment));
  std::string key = assignment.substr(0, eq);
  key.erase(key.find_last_not_of(" \t") + 1);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}}; // not TOML: take it as a string ("550 m/s")
  }
  ParameterTableAccess::store(*this, key, *parsed.get("v"), "--set");
}

const ParamValue& ParameterTable::get(const std::string& key, ParamType type) const {
  if (auto it = values_.find(key); it != values_.end()) return it->second;
  if (auto it = defaults_.find(key); it != defaults_.end()) return it->second;
  const ParamDecl* d = schema_.match(key);
  if (!d) throw std::logic_error("undeclared key asked for: " + key);
  if (d->type != type) throw std::logic_error("key asked for with another type: " + key);
  if (!d->fallback)
    throw InputError(
        fmt::format("{}: missing key '{}' (expected {}: {})", file_, key, expectation(*d), d->doc));
  const auto parsed = toml::parse("v = " + *d->fallback);
  return defaults_[key] =
             ParameterTableAccess::convert(*this, key, *d, *parsed.get("v"), "default");
}

bool ParameterTable::given(const std::string& key) const {
  return values_.count(key) > 0;
}

std::string ParameterTable::source(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? "" : it->second.source;
}

void ParameterTable::set_derived(const std::string& key, const std::string& text,
                                 const std::string& source) {
  ParameterTableAccess::store(*this, key, toml::value<std::string>(text), source);
}

bool ParameterTable::has(const std::string& key) const {
  if (values_.count(key)) return true;
  const ParamDecl* d = schema_.match(key);
  return d && d->fallback;
}

double ParameterTable::number(const std::string& key) const {
  return get(key, ParamType::number).number;
}
std::optional<double> ParameterTable::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}
long ParameterTable::integer(const std::string& key) const {
  return get(key, ParamType::integer).integer;
}
bool ParameterTable::boolean(const std::string& key) const {
  return get(key, ParamType::boolean).boolean;
}
std::string ParameterTable::string(const std::string& key) const {
  return get(key, ParamType::string).text;
}
std::vector<std::string> ParameterTable::string_list(const std::string& key) const {
  return get(key, ParamType::string_list).list;
}

std::vector<std::string> ParameterTable::instances(const std::string& prefix) const {
  std::vector<std::string> names;
  std::set<std::string> seen;
  const std::string p = prefix + ".";
  for (const auto& [key, v] : values_) {
    if (key.rfind(p, 0) != 0) continue;
    const std::string rest = key.substr(p.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (seen.insert(name).second) names.push_back(name);
  }
  return names;
}

std::string ParameterTable::resolved_toml() const {
  std::map<std::string, std::pair<const ParamValue*, const ParamDecl*>> all;
  for (const auto& [k, v] : values_)
    all[k] = {&v, schema_.match(k)};
  for (const auto& d : schema_.declarations()) {
    if (!d.fallback) continue;
    const auto star = d.key.find('*');
    std::vector<std::string> keys;
    if (star == std::string::npos) {
      keys.push_back(d.key);
    } else {
      const std::string prefix = d.key.substr(0, star - 1);
      for (const auto& name : instances(prefix))
        keys.push_back(prefix + "." + name + d.key.substr(star + 1));
    }
    for (const auto& k : keys)
      if (!all.count(k)) all[k] = {&get(k, d.type), &d};
  }
  std::string out = fmt::format("# fully resolved input of {} (SI units)\n", file_);
  for (const auto& [k, pv] : all) {
    const ParamValue& v = *pv.first;
    const ParamDecl& d = *pv.second;
    std::string text;
    switch (v.type) {
    case ParamType::number:
      text = d.dimension == dim::none ? fmt::format("{:.17g}", v.number)
                                      : "\"" + format_quantity(v.number, d.dimension) + "\"";
      break;
    case ParamType::integer:
      text = std::to_string(v.integer);
      break;
    case ParamType::boolean:
      text = v.boolean ? "true" : "false";
      break;
    case ParamType::string:
      text = "\"" + v.text + "\"";
      break;
    case ParamType::string_list:
      text = "[";
      for (size_t i = 0; i < v.list.size(); ++i)
        text += (i ? ", \"" : "\"") + v.list[i] + "\"";
      text += "]";
      break;
    }
    const bool derived = v.source.rfind("from ", 0) == 0;
    out += fmt::format("{} = {}  # {}{}\n", k, text, d.doc,
                       v.source == "default" ? " [default]"
                       : derived             ? " [" + v.source + "]"
                                             : "");
  }
  return out;
}

} // namespace sb
