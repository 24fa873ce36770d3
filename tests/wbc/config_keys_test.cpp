// The controller's config keys (wbc_config_keys.hpp) against their three other homes: the
// defaults of WbcConfig{}, the YAML of wbc-step(1)'s CONFIGURATION and the Parameters table of
// lib/wbc/README.md. A default changed in one of them and not the others fails here.
#include "stride/wbc/wbc_config_keys.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace stride::wbc {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// key path -> value text of the YAML example in the man page's CONFIGURATION section: top-level
// "section:" opens a section for the indented lines below, "section: {k: v, ...}" is inline.
std::map<std::string, std::string> manPageDefaults(const std::string& page) {
  std::string text = page.substr(page.find(".SH CONFIGURATION"));
  text = text.substr(0, text.find("\n.SH ", 1));
  text = std::regex_replace(text, std::regex(R"(\\-)"), "-");
  std::map<std::string, std::string> out;
  std::istringstream lines(text);
  std::string line, section;
  bool in_example = false;
  const std::regex pair(R"(([a-z_]+):\s*([^,{}#]+))");
  while (std::getline(lines, line)) {
    if (line.rfind(".EX", 0) == 0) in_example = true;
    if (line.rfind(".EE", 0) == 0) in_example = false;
    if (!in_example || line.empty() || line[0] == '.') continue;
    line = line.substr(0, line.find('#'));
    const bool indented = line[0] == ' ';
    const std::string body = trim(line);
    const auto colon = body.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = body.substr(0, colon), rest = trim(body.substr(colon + 1));
    if (!indented) section = key;
    if (!indented && rest.empty()) continue;
    if (!indented && rest[0] == '{') {
      for (std::sregex_iterator it(rest.begin(), rest.end(), pair), end; it != end; ++it)
        out[section + "." + (*it)[1].str()] = trim((*it)[2].str());
    } else if (indented) {
      out[section + "." + key] = rest;
    } else {
      out[key] = rest;
    }
  }
  return out;
}

// entry -> default text of the README's Parameters table: rows "| `a`, `b` | 1, 2 | ... |",
// each value up to its first space (a unit or a remark follows).
std::map<std::string, std::string> readmeDefaults(const std::string& readme) {
  std::map<std::string, std::string> out;
  std::istringstream lines(readme);
  std::string line;
  const std::regex row(R"(^\| ([^|]+) \| ([^|]+) \|)");
  const std::regex name("`([a-z_.]+)`");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const std::string names = m[1].str(), values = m[2].str();
    std::vector<std::string> keys, texts;
    for (std::sregex_iterator it(names.begin(), names.end(), name), end; it != end; ++it)
      keys.push_back((*it)[1].str());
    std::istringstream v(values);
    std::string item;
    while (std::getline(v, item, ',')) texts.push_back(trim(item).substr(0, trim(item).find(' ')));
    if (keys.size() != texts.size()) continue;
    for (std::size_t i = 0; i < keys.size(); ++i) out[keys[i]] = texts[i];
  }
  return out;
}

double number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && *end == '\0') << where << ": '" << text << "' is not a number";
  return v;
}

TEST(WbcConfigKeys, DefaultsAgreeWithTheManPageAndTheReadme) {
  const WbcConfig defaults;
  const auto man = manPageDefaults(readFile(STRIDE_SOURCE_DIR "/man/man1/wbc-step.1"));
  const auto readme = readmeDefaults(readFile(STRIDE_SOURCE_DIR "/lib/wbc/README.md"));
  for (const WbcConfigKey& k : wbcConfigKeys()) {
    const std::string key(k.key);
    const double value = k.field(defaults);
    ASSERT_TRUE(man.count(key)) << key << " is not in wbc-step(1), CONFIGURATION";
    EXPECT_EQ(number(man.at(key), "wbc-step(1) " + key), value) << key << " in wbc-step(1)";
    ASSERT_TRUE(readme.count(key)) << key << " is not in lib/wbc/README.md, Parameters";
    EXPECT_EQ(number(readme.at(key), "README " + key), value) << key << " in lib/wbc/README.md";
  }
}

}  // namespace
}  // namespace stride::wbc
