#include "workbench/output/atomic_file.hpp"

#include "workbench/base/error.hpp"

#include <cerrno>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <random>
#include <system_error>

namespace sb {

std::filesystem::path temporary_next_to(const std::filesystem::path& file) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(file.string() + ": cannot create its folder: " + ec.message());
  std::random_device device;
  return file.string() + ".tmp" + std::to_string(device());
}

void commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write: " + ec.message());
  }
}

void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write) {
  const auto tmp = temporary_next_to(file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(fmt::format("{}: cannot open for writing: {}", tmp.string(),
                                   std::generic_category().message(errno)));
    write(out);
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(fmt::format("{}: write failed", tmp.string()));
    }
  }
  commit_temporary(tmp, file);
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  write_file_atomically(file, [&](std::ostream& out) { out << text; });
}

std::string read_file_text(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string() + ": " + what + " not found or not readable");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace sb
