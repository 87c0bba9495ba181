#include "table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "haptos/scenario/parse.hpp"

namespace haptos::scenario::detail {
namespace {

std::string_view first_word(std::string_view key) {
  return key.substr(0, key.find('_'));
}

// A word this short ("t", "q") says too little to guess the intended key from.
constexpr std::size_t kMinSuggestWord_chars = 3;


std::string range_text(double min, double max) {
  return "[" + format_number(min) + ", " + format_number(max) + "]";
}

}  // namespace

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string format_number(double value) {
  constexpr int kMaxDigits = 17;  // enough for any double to round-trip
  char buffer[64];
  for (int digits = 1; digits <= kMaxDigits; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) {
      break;
    }
  }
  return buffer;
}

std::string where(const std::string& file, const toml::node* at) {
  std::string out = file;
  if (at != nullptr && at->source().begin.line != 0) {
    out += ":" + std::to_string(at->source().begin.line) + ":" +
           std::to_string(at->source().begin.column);
  } else {
    out += ":1:1";
  }
  return out + ": ";
}

TableReader::TableReader(const toml::table& table, const std::string& file, std::string path)
    : table_(table), file_(file), path_(std::move(path)) {}

std::string TableReader::key_path(std::string_view key) const {
  if (path_.empty()) {
    return std::string(key);
  }
  if (key.empty()) {
    return path_;
  }
  return path_ + "." + std::string(key);
}

void TableReader::fail(std::string_view key, const std::string& reason,
                       const toml::node* at) const {
  const toml::node* origin = at != nullptr ? at : &table_;
  throw ScenarioError(where(file_, origin) + key_path(key) + ": " + reason);
}

const toml::node* TableReader::node(std::string_view key) const {
  if (std::find(expected_.begin(), expected_.end(), key) == expected_.end()) {
    expected_.emplace_back(key);
  }
  return table_.get(key);
}

bool TableReader::has(std::string_view key) const { return node(key) != nullptr; }

const toml::node& TableReader::require(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) {
    fail(key, "missing (required)");
  }
  return *n;
}

double TableReader::number(std::string_view key, double min, double max,
                           std::optional<double> fallback) const {
  if (fallback && !has(key)) {
    return *fallback;
  }
  const toml::node& n = require(key);
  double value = 0.0;
  if (const auto* i = n.as_integer()) {
    value = static_cast<double>(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    value = f->get();
  } else {
    fail(key, "expected a number, got " + type_name(n), &n);
  }
  if (!std::isfinite(value) || value < min || value > max) {
    fail(key, format_number(value) + " is outside " + range_text(min, max), &n);
  }
  return value;
}

std::int64_t TableReader::integer(std::string_view key, std::int64_t min, std::int64_t max,
                                  std::optional<std::int64_t> fallback) const {
  if (fallback && !has(key)) {
    return *fallback;
  }
  const toml::node& n = require(key);
  const auto* i = n.as_integer();
  if (i == nullptr) {
    fail(key, "expected an integer, got " + type_name(n), &n);
  }
  const std::int64_t value = i->get();
  if (value < min || value > max) {
    fail(key, std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]",
         &n);
  }
  return value;
}

bool TableReader::boolean(std::string_view key, std::optional<bool> fallback) const {
  if (fallback && !has(key)) {
    return *fallback;
  }
  const toml::node& n = require(key);
  const auto* b = n.as_boolean();
  if (b == nullptr) {
    fail(key, "expected true or false, got " + type_name(n), &n);
  }
  return b->get();
}

std::string TableReader::string(std::string_view key, std::optional<std::string> fallback) const {
  if (fallback && !has(key)) {
    return *fallback;
  }
  const toml::node& n = require(key);
  const auto* s = n.as_string();
  if (s == nullptr) {
    fail(key, "expected a string, got " + type_name(n), &n);
  }
  return s->get();
}

std::vector<double> TableReader::number_list(std::string_view key, std::size_t count, double min,
                                             double max) const {
  const toml::node& n = require(key);
  const auto* array = n.as_array();
  if (array == nullptr) {
    fail(key, "expected an array of " + std::to_string(count) + " numbers, got " + type_name(n),
         &n);
  }
  if (array->size() != count) {
    fail(key, "expected " + std::to_string(count) + " numbers, got " +
                  std::to_string(array->size()),
         &n);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    const toml::node& element = (*array)[i];
    double value = 0.0;
    if (const auto* iv = element.as_integer()) {
      value = static_cast<double>(iv->get());
    } else if (const auto* fv = element.as_floating_point()) {
      value = fv->get();
    } else {
      fail(std::string(key) + "[" + std::to_string(i) + "]",
           "expected a number, got " + type_name(element), &element);
    }
    if (!std::isfinite(value) || value < min || value > max) {
      fail(std::string(key) + "[" + std::to_string(i) + "]",
           format_number(value) + " is outside " + range_text(min, max), &element);
    }
    out.push_back(value);
  }
  return out;
}

const toml::table* TableReader::table(std::string_view key, bool required) const {
  const toml::node* n = required ? &require(key) : node(key);
  if (n == nullptr) {
    return nullptr;
  }
  const auto* t = n->as_table();
  if (t == nullptr) {
    fail(key, "expected a table ([" + key_path(key) + "]), got " + type_name(*n), n);
  }
  return t;
}

std::vector<const toml::table*> TableReader::tables(std::string_view key) const {
  std::vector<const toml::table*> out;
  const toml::node* n = node(key);
  if (n == nullptr) {
    return out;
  }
  const auto* array = n->as_array();
  if (array == nullptr || !array->is_array_of_tables()) {
    fail(key, "expected an array of tables ([[" + key_path(key) + "]]), got " + type_name(*n), n);
  }
  for (const toml::node& element : *array) {
    out.push_back(element.as_table());
  }
  return out;
}

void TableReader::finish() const {
  for (const auto& [key, value] : table_) {
    const std::string_view name = key.str();
    if (std::find(expected_.begin(), expected_.end(), name) != expected_.end()) {
      continue;
    }
    std::string reason = "unknown key";
    const std::string_view word = first_word(name);
    for (const std::string& e : expected_) {
      const bool prefix = name.size() >= kMinSuggestWord_chars &&
                          (e.starts_with(name) || name.starts_with(e));
      if ((word.size() >= kMinSuggestWord_chars && first_word(e) == word) || prefix) {
        reason += " (did you mean '" + e + "'?)";
        break;
      }
    }
    fail(name, reason, &value);
  }
}

}  // namespace haptos::scenario::detail
