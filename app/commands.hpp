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

/// `shockbench material`: the material-point driver's own options.
struct MaterialOptions {
  std::string body;
  std::string path = "uniaxial_strain";
  double strain = 0.01; // peak path strain
  double rate = 1e4;    // 1/s
  int steps_per_leg = 200;
  double block_cells = 10; // the lattice block's side in particle sizes (MaterialDrive's default)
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
