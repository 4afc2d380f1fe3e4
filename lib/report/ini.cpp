#include "report/ini.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace cdem::report {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// strtod on the whole (trimmed) string: "12.1e6" yes, "12 MPa" no.
std::optional<double> to_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

Ini Ini::read(const std::string& path) {
  std::ifstream in(path);
  require(static_cast<bool>(in), path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

Ini Ini::parse(const std::string& text, const std::string& path) {
  Ini ini;
  ini.path_ = path;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == ';' || line[0] == '#' || line[0] == '[') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;  // a bare flag name: the tools read it as "true"
    const std::string key = trim(line.substr(0, eq));
    std::string value = line.substr(eq + 1);
    const std::size_t comment = value.find(';');
    if (comment != std::string::npos) value.erase(comment);
    value = trim(value);
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
        value.back() == value.front())
      value = value.substr(1, value.size() - 2);
    if (!key.empty()) ini.values_[key] = value;
  }
  return ini;
}

const std::string& Ini::text(const std::string& key) const {
  auto it = values_.find(key);
  require(it != values_.end(), path_ + ": no key " + key);
  return it->second;
}

std::string Ini::text_or(const std::string& key, const std::string& fallback) const {
  auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

double Ini::number(const std::string& key) const {
  const std::string& v = text(key);
  auto n = to_number(v);
  require(n.has_value(), path_ + ": " + key + " = '" + v + "' is not a number");
  return *n;
}

std::optional<double> Ini::maybe_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

std::vector<long> Ini::integers(const std::string& key) const {
  std::vector<long> out;
  if (!has(key)) return out;
  std::istringstream in(text(key));
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const long v = std::strtol(tok.c_str(), &end, 10);
    require(end == tok.c_str() + tok.size(), path_ + ": " + key + ": '" + tok + "' is not an integer");
    out.push_back(v);
  }
  return out;
}

bool Ini::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string v = lower(text(key));
  if (v == "true" || v == "1" || v == "yes" || v == "on" || v.empty()) return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw InputError(path_ + ": " + key + " = '" + text(key) + "' is not true or false");
}

}  // namespace cdem::report
