// The subcommands of the CLI, one function each.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sb::cli {

struct Options {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;
  std::filesystem::path cache_dir;
  std::filesystem::path out;
  std::string method;
  int threads = 1;
  long realizations = 1; // run/compare: lattice realizations (ensemble when > 1)
  bool quiet = false;
};

int check(const Options& o);
int mesh(const Options& o);
int analytic(const Options& o);
int run(const Options& o);
int compare(const Options& o);
int sweep(const Options& o, std::vector<std::string> vary, int parallel);

} // namespace sb::cli
