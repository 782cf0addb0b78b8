// Reads the keys of one TOML table with the checks every file of ours gets: numbers finite
// and in range, strings, choices, lists; an error names the file, the line and the key
// (or the --set setting it came from). Shared by the scene and the vehicle readers.
#pragma once

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "base/excerpt.h"
#include "base/input_error.h"
#include "base/range.h"
#include "io/scene_file.h"

namespace vtol::io {

using base::Range;

// The keys that --set settings gave, and the setting each came from: an error in one names
// the setting, not the file.
using SettingOrigins = std::map<std::string, std::string>;

inline int LineOf(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// Reads the keys of one TOML table, remembering which it consumed so that anything left
// over can be rejected as unknown.
class TableReader {
 public:
  // With `keys`, every numeric key read is also described there (SceneKeys()).
  TableReader(const toml::table& table, const std::filesystem::path& file, std::string prefix,
              std::vector<SceneKey>* keys = nullptr, const SettingOrigins* origins = nullptr)
      : table_(table), file_(file), prefix_(std::move(prefix)), keys_(keys), origins_(origins) {}

  // Where a reader of the file finds its keys, for the message on an unknown one.
  void SetKeysDoc(const char* doc) { keys_doc_ = doc; }

  double Number(const std::string& key, double fallback, const Range& range) {
    Describe(key, fallback, range);
    const toml::node* n = Take(key);
    if (!n) return fallback;
    return NumberAt(*n, key, range, "must be a number", "must be finite", "must lie in ");
  }

  std::optional<double> OptionalNumber(const std::string& key,
                                       const Range& range = {-1e9, 1e9, false, false}) {
    if (!table_.contains(key)) {
      Describe(key, std::nullopt, range);
      used_.insert(key);
      return std::nullopt;
    }
    return Number(key, 0, range);
  }

  // The line of `key` if the table sets it, else 0.
  int LineOfKey(const std::string& key) const {
    const toml::node* n = table_.get(key);
    return n ? LineOf(*n) : 0;
  }

  int Integer(const std::string& key, int fallback, int lo, int hi) {
    const toml::node* n = Take(key);
    if (!n) return fallback;
    auto i = n->as_integer();
    if (!i) Fail(*n, key, "must be an integer");
    if (i->get() < lo || i->get() > hi) {
      Fail(*n, key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(i->get());
  }

  std::string String(const std::string& key, const std::string& fallback) {
    const toml::node* n = Take(key);
    if (!n) return fallback;
    auto s = n->as_string();
    if (!s) Fail(*n, key, "must be a string");
    return s->get();
  }

  // A string that must be one of `options`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<std::string> options) {
    const toml::node* n = table_.get(key);
    const std::string v = String(key, fallback);
    if (std::find(options.begin(), options.end(), v) == options.end()) {
      std::string list;
      for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
      Fail(*n, key, fmt::format("must be one of {}, not \"{}\"", list, base::Excerpt(v)));
    }
    return v;
  }

  bool Has(const std::string& key) const { return table_.contains(key); }

  // A list of numbers, `[1, 2.5]`, as rows of one; or a list of such lists, `[[1, 2], [3, 4]]`,
  // a row each; every number in `range`. Empty if absent.
  std::vector<std::vector<double>> NumberRows(const std::string& key, const Range& range) {
    const toml::node* n = Take(key);
    std::vector<std::vector<double>> rows;
    if (!n) return rows;
    const toml::array* a = n->as_array();
    if (!a) Fail(*n, key, "must be a list of numbers, [a, b, ...]");
    const auto number = [&](const toml::node& e) {
      return NumberAt(e, key, range, "must hold numbers only", "must hold finite numbers",
                      "must hold numbers in ");
    };
    if (!a->empty() && a->front().is_array()) {
      for (const toml::node& row : *a) {
        const toml::array* r = row.as_array();
        if (!r) Fail(row, key, "must be a list of numbers or a list of such lists, not both");
        rows.emplace_back();
        for (const toml::node& e : *r) rows.back().push_back(number(e));
      }
    } else {
      rows.emplace_back();
      for (const toml::node& e : *a) rows.back().push_back(number(e));
    }
    return rows;
  }

  // A list of strings, ["a", "b"]; empty if absent.
  std::vector<std::string> Strings(const std::string& key) {
    const toml::node* n = Take(key);
    std::vector<std::string> out;
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) Fail(*n, key, "must be a list of strings, [\"a\", \"b\"]");
    for (const toml::node& e : *a) {
      if (!e.as_string()) Fail(e, key, "must hold strings only");
      out.push_back(e.as_string()->get());
    }
    return out;
  }

  // The tables of an array of tables, [[key]]; none if absent.
  std::vector<const toml::table*> Tables(const std::string& key) {
    const toml::node* n = Take(key);
    std::vector<const toml::table*> tables;
    if (!n) return tables;
    const toml::array* a = n->as_array();
    if (!a) Fail(*n, key, "must be an array of tables, [[" + key + "]]");
    for (const toml::node& e : *a) {
      if (!e.as_table()) Fail(e, key, "must be an array of tables, [[" + key + "]]");
      tables.push_back(e.as_table());
    }
    return tables;
  }

  // Fails at `key`'s line (or its setting), or without a line if the table lacks it.
  [[noreturn]] void FailKey(const std::string& key, const std::string& reason) const {
    const toml::node* n = table_.get(key);
    if (n) Fail(*n, key, reason);
    throw InputError(file_, 0, fmt::format("{} {}", base::QuotedExcerpt(prefix_ + key), reason));
  }

  // A sub-table, or an empty one if absent.
  const toml::table& Table(const std::string& key) {
    const toml::node* n = Take(key);
    if (!n) return empty_;
    auto t = n->as_table();
    if (!t) Fail(*n, key, "must be a table, [" + key + "]");
    return *t;
  }

  void RejectUnknownKeys() const {
    for (auto&& [key, node] : table_) {
      const std::string k(key.str());
      if (!used_.count(k))
        Fail(node, k, "unknown key (see " + std::string(keys_doc_) + " for the keys)");
    }
  }

  [[noreturn]] void Fail(const toml::node& n, const std::string& key,
                         const std::string& reason) const {
    const auto setting =
        origins_ ? origins_->find(prefix_ + key) : SettingOrigins::const_iterator();
    // The key is quoted as an excerpt: a file's unknown key may be megabytes long.
    const std::string quoted = base::QuotedExcerpt(prefix_ + key);
    if (origins_ && setting != origins_->end()) {
      throw InputError(fmt::format("{}: {} {}", setting->second, quoted, reason));
    }
    throw InputError(file_, LineOf(n), fmt::format("{} {}", quoted, reason));
  }

 private:
  // The number at n, checked: the reasons name what is wrong.
  double NumberAt(const toml::node& n, const std::string& key, const Range& range,
                  const char* not_number, const char* not_finite, const char* outside) const {
    double v = 0;
    if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
      v = f->get();
    } else {
      Fail(n, key, not_number);
    }
    if (!std::isfinite(v)) Fail(n, key, not_finite);
    if (!range.Contains(v)) Fail(n, key, outside + range.Text());
    return v;
  }

  const toml::node* Take(const std::string& key) {
    used_.insert(key);
    return table_.get(key);
  }

  void Describe(const std::string& key, std::optional<double> fallback, const Range& r) {
    if (keys_) keys_->push_back({prefix_ + key, fallback, r.lo, r.hi, r.lo_open, r.hi_open});
  }

  const toml::table& table_;
  const std::filesystem::path& file_;
  std::string prefix_;
  std::vector<SceneKey>* keys_;
  const SettingOrigins* origins_;
  std::set<std::string> used_;
  toml::table empty_;
  const char* keys_doc_ = "docs/SCENES.md";
};

}  // namespace vtol::io
