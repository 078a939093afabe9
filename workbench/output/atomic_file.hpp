// Final files are written atomically: into a temporary file in the same folder (a name unique
// to this process, since parallel sweep jobs share output and cache folders), then renamed, so a
// reader never sees half a file and an interrupted run leaves the previous one intact.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace sb {

/// A fresh temporary path next to `file`, its folder created. Throws InputError.
std::filesystem::path temporary_next_to(const std::filesystem::path& file);

/// Renames `tmp` onto `file` (removing `tmp` on failure). Throws InputError.
void commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& file);

/// Writes what `write` puts into the stream to `file` atomically. Throws InputError.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);

/// Writes `text` to `file` atomically. Throws InputError.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

/// The whole file as bytes. Throws InputError "<file>: <what> not found or not readable".
std::string read_file_text(const std::filesystem::path& file, const std::string& what);

} // namespace sb
