// Strict TOML reading with file/line/key diagnostics (toml++ source regions).
#include "golden/testbed/toml_reader.hpp"

#include <cmath>
#include <sstream>

namespace wf::golden {

TomlReader::TomlReader(const toml::table* table, std::string prefix, std::shared_ptr<const std::string> file)
    : table_(table), prefix_(std::move(prefix)), file_(std::move(file)) {}

std::string TomlReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlReader::fail_at(const toml::node* node, std::string_view key, const std::string& what) const {
  std::uint32_t line = 0;
  if (node != nullptr) line = node->source().begin.line;
  if (line == 0 && table_ != nullptr) line = table_->source().begin.line;
  std::ostringstream msg;
  msg << *file_ << ':';
  if (line > 0) msg << line << ':';  // a key missing from the top level has no line to point at
  msg << " key '" << dotted(key) << "': " << what;
  throw ScenarioError(msg.str());
}

void TomlReader::fail(std::string_view key, const std::string& what) const {
  const toml::node* node = table_ != nullptr ? table_->get(key) : nullptr;
  fail_at(node, key, what);
}

void TomlReader::order(bool ok, std::string_view first, std::string_view second, const std::string& what) const {
  if (ok) return;
  fail(has(second) || !has(first) ? second : first, what);
}

bool TomlReader::has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

const toml::node* TomlReader::lookup(std::string_view key) {
  read_.emplace(key);
  return table_ != nullptr ? table_->get(key) : nullptr;
}

double TomlReader::as_number(const toml::node& node, std::string_view key, double lo, double hi) const {
  double v = 0.0;
  if (const auto* f = node.as_floating_point()) {
    v = f->get();
  } else if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    fail_at(&node, key, "expected a number");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream msg;
    msg << "value " << v << " out of range [" << lo << ", " << hi << "]";
    fail_at(&node, key, msg.str());
  }
  return v;
}

double TomlReader::number(std::string_view key, double def, double lo, double hi) {
  const toml::node* n = lookup(key);
  return n == nullptr ? def : as_number(*n, key, lo, hi);
}

double TomlReader::required_number(std::string_view key, double lo, double hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) fail_at(nullptr, key, "required key is missing");
  return as_number(*n, key, lo, hi);
}

std::int64_t TomlReader::integer(std::string_view key, std::int64_t def, std::int64_t lo, std::int64_t hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return def;
  const auto* i = n->as_integer();
  if (i == nullptr) fail_at(n, key, "expected an integer");
  const std::int64_t v = i->get();
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "value " << v << " out of range [" << lo << ", " << hi << "]";
    fail_at(n, key, msg.str());
  }
  return v;
}

bool TomlReader::boolean(std::string_view key, bool def) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return def;
  const auto* b = n->as_boolean();
  if (b == nullptr) fail_at(n, key, "expected true or false");
  return b->get();
}

std::string TomlReader::string(std::string_view key, std::string def) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return def;
  const auto* s = n->as_string();
  if (s == nullptr) fail_at(n, key, "expected a string");
  return s->get();
}

std::string TomlReader::choice(std::string_view key, std::string def,
                               std::initializer_list<std::string_view> allowed) {
  std::string v = string(key, std::move(def));
  for (const auto a : allowed) {
    if (v == a) return v;
  }
  std::string list;
  for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  fail(key, "'" + v + "' is not one of: " + list);
}

const toml::array* TomlReader::array(std::string_view key, const std::string& what) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return nullptr;
  const auto* a = n->as_array();
  if (a == nullptr) fail_at(n, key, what);
  return a;
}

Vec3 TomlReader::as_vec3(const toml::node& node, std::string_view key, double lo, double hi,
                         const std::string& what) const {
  const auto* a = node.as_array();
  if (a == nullptr || a->size() != 3) fail_at(&node, key, what);
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = as_number(*a->get(static_cast<std::size_t>(i)), key, lo, hi);
  return v;
}

Vec3 TomlReader::vec3(std::string_view key, const Vec3& def, double lo, double hi) {
  const toml::node* n = lookup(key);
  return n == nullptr ? def : as_vec3(*n, key, lo, hi, "expected an array of 3 numbers");
}

std::vector<double> TomlReader::numbers(std::string_view key, std::vector<double> def, double lo, double hi) {
  const toml::array* a = array(key, "expected an array of numbers");
  if (a == nullptr) return def;
  std::vector<double> out;
  out.reserve(a->size());
  for (const auto& e : *a) out.push_back(as_number(e, key, lo, hi));
  return out;
}

std::vector<std::string> TomlReader::strings(std::string_view key, std::vector<std::string> def) {
  const toml::array* a = array(key, "expected an array of strings");
  if (a == nullptr) return def;
  std::vector<std::string> out;
  for (const auto& e : *a) {
    const auto* s = e.as_string();
    if (s == nullptr) fail_at(&e, key, "expected an array of strings");
    out.push_back(s->get());
  }
  return out;
}

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> out;
  if (table_ == nullptr) return out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

std::uint32_t TomlReader::line_of(std::string_view key) const {
  const toml::node* n = table_ != nullptr ? table_->get(key) : nullptr;
  if (n != nullptr) return n->source().begin.line;
  return table_ != nullptr ? table_->source().begin.line : 0;
}

std::vector<Vec3> TomlReader::vec3_list(std::string_view key, std::vector<Vec3> def, double lo, double hi) {
  const std::string what = "expected an array of [x, y, z] arrays";
  const toml::array* a = array(key, what);
  if (a == nullptr) return def;
  std::vector<Vec3> out;
  for (const auto& e : *a) out.push_back(as_vec3(e, key, lo, hi, what));
  return out;
}

TomlReader TomlReader::table(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return TomlReader(nullptr, dotted(key), file_);
  const auto* t = n->as_table();
  if (t == nullptr) fail_at(n, key, "expected a table");
  return TomlReader(t, dotted(key), file_);
}

std::vector<TomlReader> TomlReader::table_array(std::string_view key) {
  const toml::node* n = lookup(key);
  std::vector<TomlReader> out;
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables()) fail_at(n, key, "expected an array of tables [[" + dotted(key) + "]]");
  std::size_t index = 0;
  for (const auto& e : *a) {
    out.emplace_back(e.as_table(), dotted(key) + "[" + std::to_string(index++) + "]", file_);
  }
  return out;
}

void TomlReader::finish() const {
  if (table_ == nullptr) return;
  for (const auto& [k, v] : *table_) {
    if (read_.find(k.str()) == read_.end()) {
      std::uint32_t line = k.source().begin.line;
      if (line == 0) line = v.source().begin.line;
      std::ostringstream msg;
      msg << *file_ << ':' << line << ": key '" << dotted(k.str()) << "': unknown key";
      throw ScenarioError(msg.str());
    }
  }
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file << ':' << e.source().begin.line << ": TOML syntax error: " << e.description();
    throw ScenarioError(msg.str());
  }
}

}  // namespace wf::golden
