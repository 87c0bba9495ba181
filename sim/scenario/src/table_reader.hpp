// Checked reading of one TOML table of a scenario: each value by key with its type and range, a
// default when the key is optional, and every failure as one ScenarioError line
// `file:line:col: path.key: reason` pointing at the value (or at the table when the key is
// missing). finish() rejects any key no call asked for, naming the expected key that shares its
// first word ("duration_ms" → "did you mean 'duration_s'?"): units are part of the key names.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace haptos::scenario::detail {

class TableReader {
 public:
  TableReader(const toml::table& table, const std::string& file, std::string path);

  [[nodiscard]] bool has(std::string_view key) const;
  // The value's node (nullptr when absent); marks the key as expected.
  [[nodiscard]] const toml::node* node(std::string_view key) const;

  // An integer or float in [min, max]; required when `fallback` is empty.
  [[nodiscard]] double number(std::string_view key, double min, double max,
                              std::optional<double> fallback = std::nullopt) const;
  [[nodiscard]] std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max,
                                     std::optional<std::int64_t> fallback = std::nullopt) const;
  [[nodiscard]] bool boolean(std::string_view key, std::optional<bool> fallback = std::nullopt) const;
  [[nodiscard]] std::string string(std::string_view key,
                                   std::optional<std::string> fallback = std::nullopt) const;
  // Exactly N numbers, each in [min, max].
  template <std::size_t N>
  [[nodiscard]] std::array<double, N> numbers(std::string_view key, double min, double max,
                                              std::optional<std::array<double, N>> fallback =
                                                  std::nullopt) const {
    std::array<double, N> out{};
    if (!fallback || has(key)) {
      const std::vector<double> values = number_list(key, N, min, max);
      for (std::size_t i = 0; i < N; ++i) {
        out[i] = values[i];
      }
      return out;
    }
    static_cast<void>(node(key));
    return *fallback;
  }

  // A sub-table; nullptr when absent and not required.
  [[nodiscard]] const toml::table* table(std::string_view key, bool required) const;
  // An array of tables ([[key]]); empty when absent.
  [[nodiscard]] std::vector<const toml::table*> tables(std::string_view key) const;

  // Fails on the first key no accessor above asked for.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& reason,
                         const toml::node* at = nullptr) const;

  [[nodiscard]] std::string key_path(std::string_view key) const;
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const toml::table& raw() const noexcept { return table_; }

 private:
  [[nodiscard]] const toml::node& require(std::string_view key) const;
  [[nodiscard]] std::vector<double> number_list(std::string_view key, std::size_t count,
                                                double min, double max) const;

  const toml::table& table_;
  const std::string& file_;
  std::string path_;
  mutable std::vector<std::string> expected_;
};

// "a table", "an integer", ... for error messages.
[[nodiscard]] std::string type_name(const toml::node& node);

// `file:line:col: ` for a node (the table's start when the node has no source region).
[[nodiscard]] std::string where(const std::string& file, const toml::node* at);

// Shortest decimal text that reads back as the same double.
[[nodiscard]] std::string format_number(double value);

}  // namespace haptos::scenario::detail
