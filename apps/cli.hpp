#pragma once
// Shared command-line plumbing: every command prints one "error: ..." line and exits 2 on bad
// input, exits 1 on a runtime failure, and never shows a stack trace.
#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <string>

namespace fb::cli {

namespace po = boost::program_options;

/// Bad input: reported as one line, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline void requireFinite(double v, const std::string& name) {
  if (!std::isfinite(v)) throw UsageError("--" + name + " must be a finite number");
}

/// Parses argv (with positional arguments when `pos` is given); prints help and exits 0 on --help.
inline po::variables_map parse(int argc, char** argv, const po::options_description& desc,
                               const std::string& usage, const po::positional_options_description* pos = nullptr) {
  po::variables_map vm;
  try {
    auto parser = po::command_line_parser(argc, argv).options(desc);
    if (pos) parser.positional(*pos);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n\n" << desc << "\n";
      std::exit(0);
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return vm;
}

/// An error message folded onto one line (a file's bytes may put line breaks into it).
inline std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// Runs a command's body and maps exceptions to one line on stderr and an exit code.
inline int run(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << name << ": error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << oneLine(e.what()) << "\n";
    return 1;
  }
}

}  // namespace fb::cli
