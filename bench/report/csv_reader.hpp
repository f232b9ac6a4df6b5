#pragma once
// Reads back the CSV texbench writes (RFC 4180: quoted fields may hold commas, quotes and line
// breaks). Used by `texbench merge`, the multi-process runner and the gate, so every error names
// the file and the line.
#include <string>
#include <vector>

namespace texbench {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> lines;                      // each row's first line in the file (1-based)

  // The index of a column. Throws UsageError naming the file when it is absent.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
};

// Throws UsageError for a missing or unreadable file (core/input_file.hpp: regular files only,
// bounded), an empty one (no header), an unterminated quote, a last row without its line end
// (a file cut short), or a row whose field count differs from the header's.
CsvTable readCsv(const std::string& path);
CsvTable parseCsv(const std::string& text, const std::string& path);

}  // namespace texbench
