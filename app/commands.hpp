// The subcommands of the CLI, one function each.
#pragma once

#include "app/material_study.hpp"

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

/// `shockbench material`: the material-point driver's own options.
/// The drive's settings and defaults are MaterialDrive's (the CLI binds into them); the path is
/// named on the command line and parsed into drive.kind, the realizations are Options'.
struct MaterialOptions {
  std::string body;
  std::string path = strain_path_name(MaterialDrive{}.kind);
  MaterialDrive drive;
};

/// Makes `out` a folder one can write into (creating it), or throws InputError naming the path
/// and what is wrong (a file of that name, no permission, a read-only file system).
void prepare_out_dir(const std::filesystem::path& out);

int check(const Options& o);
int mesh(const Options& o);
int analytic(const Options& o);
int run(const Options& o);
int compare(const Options& o);
int sweep(const Options& o, std::vector<std::string> vary, int parallel);
int stability(const Options& o, bool full, int parallel);
int material(const Options& o, const MaterialOptions& m);

} // namespace sb::cli
