// SPDX-License-Identifier: MIT
#pragma once
// Output files that are complete or absent: bytes go to a temporary name and
// are renamed once all of them are on disk, so a full disk, a file-size limit
// or a kill never leaves a partial file under the final name. Errors name the
// file and the system's reason ("No space left on device", "File too large").

#include <string>
#include <string_view>

namespace ovaldem::solver {

// Writes `bytes` to `temp` (default: path + ".part") and renames it to
// `path`. Throws std::runtime_error "cannot write PATH: REASON" and removes
// the temporary file when any step fails.
void write_file_atomically(const std::string& path, std::string_view bytes, const std::string& temp = "");

// Creates `dir` if need be and checks that a file can be made in it, so that a
// run refuses an unusable output before it starts. Throws std::runtime_error
// "cannot write to the WHAT directory DIR: REASON".
void require_writable_directory(const std::string& dir, const std::string& what);

// A small text file whole: written under a temporary name unique to this
// process and renamed (two processes, points of a study, may write the same
// file), or read ("" for a missing file).
void write_text_file(const std::string& path, const std::string& text);
std::string read_text_file(const std::string& path);

// A CSV field (RFC 4180): quoted, its quotes doubled, where it holds a
// comma, a quote or a line break; a line break becomes a space, so that a
// row is a line.
std::string csv_field(const std::string& text);

// "cannot write PATH: REASON" from errno, for stream writers that found their
// stream failed (EIO when errno says nothing).
std::string write_error(const std::string& path);

}  // namespace ovaldem::solver
