// Reads the numbers of the shared test vectors (shared/spec/vectors/*.json) for the native
// tests: a minimal reader, enough for numbers and nested arrays of numbers.
#pragma once

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hedgehog_test {

// The whole file, or a failed check naming it.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The numbers of the JSON value after the occurrence-th "key": (a number or nested arrays of
// numbers), flattened in order.
inline std::vector<double> json_numbers(const std::string& text, const std::string& key,
                                        int occurrence = 0) {
  std::size_t at = text.find("\"" + key + "\"");
  for (int i = 0; i < occurrence && at != std::string::npos; ++i)
    at = text.find("\"" + key + "\"", at + 1);
  REQUIRE_MESSAGE(at != std::string::npos, "no key " << key);
  std::size_t p = text.find(':', at) + 1;
  while (text[p] == ' ') ++p;
  std::vector<double> out;
  int depth = 0;
  do {
    const char ch = text[p];
    if (ch == '[') {
      ++depth, ++p;
    } else if (ch == ']') {
      --depth, ++p;
    } else if (ch == ',' || ch == ' ' || ch == '\n') {
      ++p;
    } else {
      char* end = nullptr;
      out.push_back(std::strtod(text.c_str() + p, &end));
      REQUIRE(end != text.c_str() + p);
      p = std::size_t(end - text.c_str());
    }
  } while (depth > 0);
  return out;
}

}  // namespace hedgehog_test
