#pragma once
// A flat case file (cases/<case>/case.ini, paper.ini): `key = value` lines, read the way the tools'
// --config reads them (CLI11's INI rules: a line starting with ';' or '#' is a comment, and so is
// everything from a ';' after the '='; surrounding quotes are removed; [sections] are ignored).
// Values are kept as text: paper.ini also holds the paper's words ("-text" keys).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cdem::report {

class Ini {
 public:
  Ini() = default;
  /// Reads a file; InputError naming it if it cannot be opened.
  static Ini read(const std::string& path);
  /// Parses text (path is only used in error messages).
  static Ini parse(const std::string& text, const std::string& path);

  const std::string& path() const { return path_; }
  bool empty() const { return values_.empty(); }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// The value; InputError "PATH: no key KEY" if absent.
  const std::string& text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  /// The value as a number; InputError naming the file and key if absent or not a number.
  double number(const std::string& key) const;
  /// The value as a number if present; InputError if present but not a number.
  std::optional<double> maybe_number(const std::string& key) const;
  /// A whitespace-separated list of integers (e.g. ensemble-seeds = 1 2 3); empty if absent.
  std::vector<long> integers(const std::string& key) const;
  /// A value read as the tools read a flag: true/false/1/0/yes/no/on/off; fallback if absent.
  bool flag(const std::string& key, bool fallback) const;

 private:
  std::string path_;
  std::map<std::string, std::string> values_;
};

}  // namespace cdem::report
